// Particles to a grid by the SPH kernel (wisp/volume.h).
//
// The grid is filled by gathering rather than scattering with atomics: the z
// layers are cut into slabs, each particle is listed in the slabs its support
// reaches, and each thread fills whole slabs. Every voxel's sum is of whole
// multiples of a unit (2^-40 of the field's largest term anywhere), so it is
// the same bits on any number of threads and over any number of processes,
// each adding its own particles (PieceJoin).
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

#include "core/fixed_point.h"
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

// What a source adds to a voxel, per unit of kernel weight: the optics
// (density to blue), then what only the fields need (cover to momentum).
enum Field : std::size_t { kDensity, kExtinction, kRed, kGreen, kBlue, kCover, kHeat, kMomX, kMomY, kMomZ, kFields };

void terms_of(const Source& s, float* t) {
  t[kDensity] = s.mass;
  t[kExtinction] = s.extinction;
  t[kRed] = s.r;
  t[kGreen] = s.g;
  t[kBlue] = s.b;
  t[kCover] = s.volume;
  t[kHeat] = s.volume * s.temperature;
  t[kMomX] = s.volume * s.v.x;
  t[kMomY] = s.volume * s.v.y;
  t[kMomZ] = s.volume * s.v.z;
}

// Each value the largest over the processes (this one's alone without join).
void join_max(const PieceJoin* join, std::span<float> v) {
  if (join != nullptr && join->max) join->max(v);
}

// The box the grid spans, over every process's sources: their kernel
// supports within the domain, or nothing when no process has any.
bool grid_box(const std::vector<Source>& src, const SceneDef& scene, const SplatOptions& options, float support,
              const PieceJoin* join, Vec3& lo, Vec3& hi) {
  // With the fields, every particle is a source (its temperature and
  // velocity), and a few strays far from the plume would stretch the grid
  // over metres of empty voxels: it spans the visible aerosol instead, the
  // particles carrying at least kVisibleCut of the most any one carries
  // (every particle when none carries any). Strays beyond are left out.
  float most[2] = {0, src.empty() ? 0.0f : 1.0f};
  for (const Source& s : src) most[0] = std::max(most[0], s.mass);
  join_max(join, most);
  if (most[1] <= 0) return false;
  const float cut = options.fields ? most[0] * kVisibleCut : 0.0f;
  constexpr float far = std::numeric_limits<float>::max();
  float box[6] = {-far, -far, -far, -far, -far, -far};  // -lo, hi
  for (const Source& s : src) {
    if (most[0] > 0 && s.mass < cut) continue;
    box[0] = std::max(box[0], -s.x.x), box[1] = std::max(box[1], -s.x.y), box[2] = std::max(box[2], -s.x.z);
    box[3] = std::max(box[3], s.x.x), box[4] = std::max(box[4], s.x.y), box[5] = std::max(box[5], s.x.z);
  }
  join_max(join, box);
  const Vec3 r{support, support, support};
  lo = cwise_max(Vec3{-box[0], -box[1], -box[2]} - r, scene.domain.min);
  hi = cwise_min(Vec3{box[3], box[4], box[5]} + r, scene.domain.max);
  return true;
}

}  // namespace

double visible_aerosol_mass(const Particles& P, const SceneDef& scene) {
  double kg = 0;
  for (const Source& s : sources_of(P, scene, false)) kg += s.mass;
  return kg;
}

VolumeGrid splat(const Particles& P, const SceneDef& scene, const SplatOptions& options, const PieceJoin* join) {
  const CubicSpline W(scene.solver.h());
  const float support = W.support;
  const std::vector<Source> src = sources_of(P, scene, options.fields);
  const bool keep = join == nullptr || join->first;

  VolumeGrid g;
  g.voxel = options.voxel > 0 ? options.voxel : 0.5f * scene.solver.particle_spacing;
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  const bool any = grid_box(src, scene, options, support, join, lo, hi);
  auto count = [&](float voxel, float a, float b) { return std::max(1, static_cast<int>(std::ceil((b - a) / voxel)) + 1); };
  if (!any) {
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
  const std::size_t fields = options.fields ? kFields : kCover;
  std::vector<float>* out[kFields] = {&g.density, &g.extinction, &g.scatter_r, &g.scatter_g, &g.scatter_b,
                                      nullptr,    &g.temperature, &g.vx,       &g.vy,        &g.vz};
  std::vector<float> cover;
  out[kCover] = &cover;
  if (keep) {
    for (std::size_t f = 0; f < fields; ++f) out[f]->assign(n, 0.0f);
  }
  if (!any) {
    if (keep && options.fields) std::fill(g.temperature.begin(), g.temperature.end(), scene.ambient.temperature);
    return g;
  }

  // Each field's unit, from its largest term anywhere (the kernel's peak).
  float most[kFields] = {};
  for (const Source& s : src) {
    float t[kFields];
    terms_of(s, t);
    for (std::size_t f = 0; f < fields; ++f) most[f] = std::max(most[f], std::abs(t[f]));
  }
  join_max(join, std::span<float>(most, fields));
  // Terms are a source's factor times W / W(0), at most 1.
  const float peak = W.w(0), inv_peak = 1.0f / peak;
  FixedUnit unit[kFields];
  for (std::size_t f = 0; f < fields; ++f) unit[f] = FixedUnit::below(static_cast<double>(most[f]) * peak);

  const float inv = 1.0f / g.voxel;
  auto first_index = [&](float p, float o, int nmax) {
    return std::clamp(static_cast<int>(std::ceil((p - support - o) * inv)), 0, nmax);
  };
  auto last_index = [&](float p, float o, int nmax) {
    return std::clamp(static_cast<int>(std::floor((p + support - o) * inv)), -1, nmax - 1);
  };
  // Each thread fills whole slabs of z layers, so no two add to one voxel;
  // the grid is filled a chunk of slabs at a time, in whole units, and each
  // chunk joined over the processes before it becomes floats.
  constexpr int slab = 4;  // z layers per slab
  const int slabs = (g.nz + slab - 1) / slab;
  std::vector<std::vector<uint32_t>> in_slab(static_cast<std::size_t>(slabs));
  for (std::size_t i = 0; i < src.size(); ++i) {
    const int k0 = first_index(src[i].x.z, g.origin.z, g.nz), k1 = last_index(src[i].x.z, g.origin.z, g.nz);
    if (k1 < k0) continue;
    for (int s = k0 / slab; s <= k1 / slab; ++s) in_slab[static_cast<std::size_t>(s)].push_back(static_cast<uint32_t>(i));
  }
  const std::size_t layer = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  constexpr std::size_t kChunkVoxels = std::size_t{1} << 20;
  const int chunk_slabs = std::max(2, static_cast<int>(kChunkVoxels / (layer * slab)));
  std::vector<int64_t> acc;

  for (int s0 = 0; s0 < slabs; s0 += chunk_slabs) {
    const int s1 = std::min(slabs, s0 + chunk_slabs);
    const int z0 = s0 * slab, z1 = std::min(g.nz, s1 * slab);
    const std::size_t cn = layer * static_cast<std::size_t>(z1 - z0);
    acc.assign(cn * fields, 0);
#pragma omp parallel for schedule(dynamic, 1)
    for (int s = s0; s < s1; ++s) {
      const int zs = s * slab, ze = std::min(g.nz, zs + slab);
      for (uint32_t i : in_slab[static_cast<std::size_t>(s)]) {
        const Source& p = src[i];
        float t[kFields];
        terms_of(p, t);
        double q[kFields];
        for (std::size_t f = 0; f < fields; ++f) q[f] = unit[f].scaled(t[f] * peak);
        const int i0 = first_index(p.x.x, g.origin.x, g.nx), i1 = last_index(p.x.x, g.origin.x, g.nx);
        const int j0 = first_index(p.x.y, g.origin.y, g.ny), j1 = last_index(p.x.y, g.origin.y, g.ny);
        const int k0 = std::max(zs, first_index(p.x.z, g.origin.z, g.nz));
        const int k1 = std::min(ze - 1, last_index(p.x.z, g.origin.z, g.nz));
        for (int k = k0; k <= k1; ++k) {
          for (int j = j0; j <= j1; ++j) {
            for (int ii = i0; ii <= i1; ++ii) {
              const float w = W.w(length(g.center(ii, j, k) - p.x));
              if (w <= 0) continue;
              const std::size_t v = g.index(ii, j, k) - layer * static_cast<std::size_t>(z0);
              const double share = static_cast<double>(w * inv_peak);
              for (std::size_t f = 0; f < fields; ++f) acc[f * cn + v] += FixedUnit::whole(q[f] * share);
            }
          }
        }
      }
    }
    if (join != nullptr && join->sum) join->sum(acc);
    if (!keep) continue;
    const std::size_t base = layer * static_cast<std::size_t>(z0);
    for (std::size_t f = 0; f < fields; ++f) {
      float* dst = out[f]->data() + base;
      const int64_t* a = acc.data() + f * cn;
      for (std::size_t v = 0; v < cn; ++v) dst[v] = static_cast<float>(unit[f].value(a[v]));
    }
  }

  if (keep && options.fields) {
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
