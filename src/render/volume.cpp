// Particles to a grid by the SPH kernel (wisp/volume.h).
//
// The grid is filled by gathering rather than scattering with atomics: the z
// layers are cut into slabs, each particle is listed in the slabs its support
// reaches, and each thread fills whole slabs adding its particles in their
// order. Every voxel therefore sums the same terms in the same order on any
// number of threads.
//
// Temperature and velocity: sum (m/rho) f W is the SPH interpolant, exact for
// a constant field where the kernel is covered by particles. At the smoke's
// edge the particles cover only part of the kernel (sum (m/rho) W < 1), and
// the uncovered part is ambient air, so it is filled with the ambient value
// (still air, the ambient temperature) rather than normalised away: the
// fields then fall smoothly to ambient where the smoke ends.
#include "wisp/volume.h"

#include <algorithm>
#include <limits>
#include <cmath>

#include "core/kernel.h"

namespace wisp {
namespace {

struct Source {
  Vec3 x;
  float mass, extinction, r, g, b;  // kg; m^2 (times W, in 1/m^3, they give 1/m)
  float volume, temperature;        // m^3
  Vec3 v;
};

std::vector<Source> sources_of(const Particles& P, const SceneDef& scene, bool fields) {
  const auto& c = P.core();
  const auto x = P.f32(c.x), y = P.f32(c.y), z = P.f32(c.z);
  const auto vx = P.f32(c.vx), vy = P.f32(c.vy), vz = P.f32(c.vz);
  const auto rho = P.f32(c.density), T = P.f32(c.temperature);
  const AttrId mass_attr = P.find("mass"), vis_attr = P.find("visibility");
  const bool has_mass = mass_attr < P.attributes().size(), has_vis = vis_attr < P.attributes().size();
  struct Aerosol {
    std::span<const float> fraction;
    const CompositionDef* def;
  };
  std::vector<Aerosol> aerosols;
  for (const CompositionDef& cd : scene.compositions) {
    const AttrId a = P.find("aerosol_" + cd.name);
    if (a < P.attributes().size()) aerosols.push_back({P.f32(a), &cd});
  }
  const float default_mass = scene.solver.particle_mass();
  // Air mode's air is the medium: only where smoke has mixed aerosol into it
  // is it drawn, and its fields (temperature, velocity) are left out elsewhere.
  const int air = scene.air_composition();
  const auto comp = P.u8(c.composition);
  std::vector<Source> out;
  out.reserve(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const float m = has_mass ? P.f32(mass_attr)[i] : default_mass;
    const float seen = m * (has_vis ? P.f32(vis_attr)[i] : 1.0f);
    Source s{{x[i], y[i], z[i]}, 0, 0, 0, 0, 0, 0, T[i], {vx[i], vy[i], vz[i]}};
    for (const Aerosol& a : aerosols) {
      const float kg = seen * std::max(a.fraction[i], 0.0f);
      const float ext = kg * a.def->extinction;
      const float sca = ext * a.def->albedo;
      s.mass += kg;
      s.extinction += ext;
      s.r += sca * a.def->color.x;
      s.g += sca * a.def->color.y;
      s.b += sca * a.def->color.z;
    }
    s.volume = rho[i] > 0 ? m / rho[i] : 0.0f;
    const bool medium = comp[i] == air;
    if (fields && !medium ? s.volume > 0 || s.mass > 0 : s.mass > 0) out.push_back(s);
  }
  return out;
}

}  // namespace

double visible_aerosol_mass(const Particles& P, const SceneDef& scene) {
  double kg = 0;
  for (const Source& s : sources_of(P, scene, false)) kg += s.mass;
  return kg;
}

VolumeGrid splat(const Particles& P, const SceneDef& scene, const SplatOptions& options) {
  const CubicSpline W(scene.solver.h());
  const float support = W.support;
  const std::vector<Source> src = sources_of(P, scene, options.fields);

  VolumeGrid g;
  g.voxel = options.voxel > 0 ? options.voxel : 0.5f * scene.solver.particle_spacing;
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  if (!src.empty()) {
    // With the fields, every particle is a source (its temperature and
    // velocity), and a few strays far from the plume would stretch the grid
    // over metres of empty voxels: it spans the visible aerosol instead, the
    // particles carrying at least kVisibleCut of the most any one carries
    // (every particle when none carries any). Strays beyond are left out.
    float most = 0;
    for (const Source& s : src) most = std::max(most, s.mass);
    const float cut = options.fields ? most * kVisibleCut : 0.0f;
    lo = Vec3{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
    hi = -lo;
    for (const Source& s : src) {
      if (most > 0 && s.mass < cut) continue;
      lo = cwise_min(lo, s.x);
      hi = cwise_max(hi, s.x);
    }
    const Vec3 r{support, support, support};
    lo = cwise_max(lo - r, scene.domain.min);
    hi = cwise_min(hi + r, scene.domain.max);
  }
  auto count = [&](float voxel, float a, float b) { return std::max(1, static_cast<int>(std::ceil((b - a) / voxel)) + 1); };
  if (src.empty()) {
    g.origin = scene.domain.min;
    g.nx = g.ny = g.nz = 1;
  } else {
    for (;;) {
      g.nx = count(g.voxel, lo.x, hi.x);
      g.ny = count(g.voxel, lo.y, hi.y);
      g.nz = count(g.voxel, lo.z, hi.z);
      if (g.size() <= options.max_voxels) break;
      g.voxel *= 1.05f * std::cbrt(static_cast<float>(g.size()) / static_cast<float>(options.max_voxels));
    }
    g.origin = lo;
  }
  const std::size_t n = g.size();
  for (auto* f : {&g.density, &g.extinction, &g.scatter_r, &g.scatter_g, &g.scatter_b}) f->assign(n, 0.0f);
  std::vector<float> cover;
  if (options.fields) {
    for (auto* f : {&g.temperature, &g.vx, &g.vy, &g.vz}) f->assign(n, 0.0f);
    cover.assign(n, 0.0f);
  }
  if (src.empty()) {
    if (options.fields) std::fill(g.temperature.begin(), g.temperature.end(), scene.ambient.temperature);
    return g;
  }

  const float inv = 1.0f / g.voxel;
  auto first_index = [&](float p, float o, int nmax) {
    return std::clamp(static_cast<int>(std::ceil((p - support - o) * inv)), 0, nmax);
  };
  auto last_index = [&](float p, float o, int nmax) {
    return std::clamp(static_cast<int>(std::floor((p + support - o) * inv)), -1, nmax - 1);
  };
  constexpr int slab = 4;  // z layers per slab
  const int slabs = (g.nz + slab - 1) / slab;
  std::vector<std::vector<uint32_t>> in_slab(static_cast<std::size_t>(slabs));
  for (std::size_t i = 0; i < src.size(); ++i) {
    const int k0 = first_index(src[i].x.z, g.origin.z, g.nz), k1 = last_index(src[i].x.z, g.origin.z, g.nz);
    if (k1 < k0) continue;
    for (int s = k0 / slab; s <= k1 / slab; ++s) in_slab[static_cast<std::size_t>(s)].push_back(static_cast<uint32_t>(i));
  }

#pragma omp parallel for schedule(dynamic, 1)
  for (int s = 0; s < slabs; ++s) {
    const int zs = s * slab, ze = std::min(g.nz, zs + slab);
    for (uint32_t i : in_slab[static_cast<std::size_t>(s)]) {
      const Source& p = src[i];
      const int i0 = first_index(p.x.x, g.origin.x, g.nx), i1 = last_index(p.x.x, g.origin.x, g.nx);
      const int j0 = first_index(p.x.y, g.origin.y, g.ny), j1 = last_index(p.x.y, g.origin.y, g.ny);
      const int k0 = std::max(zs, first_index(p.x.z, g.origin.z, g.nz));
      const int k1 = std::min(ze - 1, last_index(p.x.z, g.origin.z, g.nz));
      for (int k = k0; k <= k1; ++k) {
        for (int j = j0; j <= j1; ++j) {
          for (int ii = i0; ii <= i1; ++ii) {
            const float w = W.w(length(g.center(ii, j, k) - p.x));
            if (w <= 0) continue;
            const std::size_t v = g.index(ii, j, k);
            g.density[v] += p.mass * w;
            g.extinction[v] += p.extinction * w;
            g.scatter_r[v] += p.r * w;
            g.scatter_g[v] += p.g * w;
            g.scatter_b[v] += p.b * w;
            if (options.fields) {
              const float vw = p.volume * w;
              cover[v] += vw;
              g.temperature[v] += vw * p.temperature;
              g.vx[v] += vw * p.v.x;
              g.vy[v] += vw * p.v.y;
              g.vz[v] += vw * p.v.z;
            }
          }
        }
      }
    }
  }

  if (options.fields) {
    const float ambient = scene.ambient.temperature;
    for (std::size_t v = 0; v < n; ++v) {
      if (cover[v] >= 1.0f) {
        const float inv_cover = 1.0f / cover[v];
        g.temperature[v] *= inv_cover;
        g.vx[v] *= inv_cover;
        g.vy[v] *= inv_cover;
        g.vz[v] *= inv_cover;
      } else {
        g.temperature[v] += (1.0f - cover[v]) * ambient;
      }
    }
  }
  return g;
}

}  // namespace wisp
