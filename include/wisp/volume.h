#pragma once
// Particles to a regular grid, by the SPH kernel: what the renderer
// ray-marches and the VDB exporter writes. Each voxel centre x gets
//   density     = sum_i m_i a_i v_i W(x - x_i, h)    kg/m^3 of visible aerosol
//   extinction  = sum_i m_i a_i v_i k_c W            1/m (k_c: the composition's m^2/kg)
//   scattering  = sum_i m_i a_i v_i k_c albedo_c colour_c W   1/m, per RGB channel
//   temperature, velocity: Shepard-normalised SPH averages, sum (m_i/rho_i) f_i W
//                / sum (m_i/rho_i) W; the ambient temperature and 0 where no particle reaches
// with m_i the particle's mass, a_i its aerosol mass fraction per composition
// ("aerosol_<name>"), v_i its visibility (fade in and out) and h the
// scene's smoothing length. The result does not depend on the thread count, nor on
// how the particles are spread over processes (PieceJoin).

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "wisp/particles.h"
#include "wisp/scene.h"

namespace wisp {

struct VolumeGrid {
  Vec3 origin{0, 0, 0};  // m, the centre of voxel (0, 0, 0)
  float voxel = 0;       // m, edge length
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> density, extinction, temperature, vx, vy, vz;
  std::vector<float> scatter_r, scatter_g, scatter_b;
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(ny) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  }
  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz); }
  Vec3 center(int i, int j, int k) const {
    return origin + Vec3{static_cast<float>(i), static_cast<float>(j), static_cast<float>(k)} * voxel;
  }
};

struct SplatOptions {
  float voxel = 0;              // m; 0 = half the particle spacing
  bool fields = true;           // also temperature and velocity (the exporters); off: optics only
  // The grid covers the particles' kernel supports, within the domain, and
  // at most this many voxels (the voxel grows to fit, and the grid says so).
  std::size_t max_voxels = 64u << 20;
};

// A picture of particles that several processes hold (a spread run): each
// process splats its own, and these join the processes' figures, every
// process calling them in the same order. The voxels' and pixels' sums are
// whole multiples of a unit (core/fixed_point.h), so the joined picture is
// the same bits as one process's of every particle.
struct PieceJoin {
  bool first = true;                            // this process gets the joined picture
  std::function<void(std::span<float>)> max;    // each value the largest over every process, on all
  std::function<void(std::span<int64_t>)> sum;  // each value summed over every process, on the first
};

// The grid of the fields (the exporters) spans the particles that carry at
// least this fraction of the most aerosol any one particle carries.
constexpr float kVisibleCut = 1e-3f;

// With `join`, every process's particles; its fields are filled only on
// join->first (the others get the grid's size and place).
VolumeGrid splat(const Particles& particles, const SceneDef& scene, const SplatOptions& options = {},
                 const PieceJoin* join = nullptr);

// kg of aerosol the particles show (each particle's aerosol times its
// visibility): 0 for a frame that renders and exports as empty.
double visible_aerosol_mass(const Particles& particles, const SceneDef& scene);

}  // namespace wisp
