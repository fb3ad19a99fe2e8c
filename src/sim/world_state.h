#pragma once
// Everything a World owns. The stages (stages.h) are free functions over it.

#include <cstdint>
#include <vector>

#include "colliders/collider.h"
#include "core/kernel.h"
#include "core/rng.h"
#include "sim/grid.h"
#include "wisp/particles.h"
#include "wisp/profile.h"
#include "wisp/scene.h"

namespace wisp {

struct EmitterState {
  Pcg32 rng{1, 0};
  double carry = 0;      // fractional particles owed by a continuous emitter
  bool fired = false;    // a burst fires once
};

// Per-cell means for the cell_average neighbour mode.
struct CellAverages {
  std::vector<float> count, x, y, z, vx, vy, vz, temperature, density, pressure, omega_mag;
};

// Per-particle state of the dfsph solves, sized only when the scene uses them.
struct DfsphScratch {
  std::vector<float> alpha, kappa_rho, error;  // alpha factor, kappa / rho, each particle's error
  void resize(std::size_t n) {
    for (auto* v : {&alpha, &kappa_rho, &error}) v->resize(n);
  }
};

// Per-particle quantities recomputed every step, kept between steps only to
// reuse their memory.
struct StepScratch {
  std::vector<float> ax, ay, az, dtemp;      // accelerations, dT/dt
  std::vector<float> wx, wy, wz, wmag;       // vorticity and its magnitude
  std::vector<float> inv_rho, p_rho2;        // 1/rho and p/rho^2, read by every pair
  std::vector<uint8_t> keep;
  std::vector<std::vector<uint32_t>> neighbours;  // one query buffer per thread
  DfsphScratch dfsph;
  static constexpr std::size_t bytes_per_particle = 10 * sizeof(float) + sizeof(uint8_t);
  void resize(std::size_t n, int threads) {
    for (auto* v : {&ax, &ay, &az, &dtemp, &wx, &wy, &wz, &wmag, &inv_rho, &p_rho2}) v->resize(n);
    keep.resize(n);
    if (neighbours.size() < static_cast<std::size_t>(threads)) neighbours.resize(static_cast<std::size_t>(threads));
  }
};

struct WorldState {
  SceneDef scene;
  CubicSpline kernel;
  float mass = 0;        // kg per particle
  Particles particles;
  Grid grid;
  GridScratch grid_scratch;
  CellAverages cells;
  StepScratch scratch;
  std::vector<EmitterState> emitters;
  std::vector<Vec3> emit_points;  // reused by the emit stage
  std::vector<Collider> colliders;

  double time = 0;
  uint64_t steps = 0;
  double last_dt = 0;
  uint32_t next_id = 0;
  float max_accel = 0;   // m/s^2, from the last forces pass (for the time step)
  uint64_t neighbour_sum = 0;  // over particles, from the last density pass
  uint32_t neighbour_max = 0;
  std::size_t neighbour_particles = 0;
  uint64_t dfsph_divergence_iterations = 0;  // corrections made, over all steps
  uint64_t dfsph_density_iterations = 0;
  Profile profile;
};

}  // namespace wisp
