// The lighting model: single scattering from two sources, scaled for the rest.
//
// Light: a directional light of irradiance E = light_color * light_intensity
// (on a surface facing it), or a point light giving E at 1 m and E / r^2 at r.
// A Lambertian surface of albedo a reflects a E cos / pi.
//
// Phase function: Henyey-Greenstein with g = 0.3. Smoke's micron particles
// scatter more forward than that (g 0.6 to 0.8), but what reaches the eye
// after many scatterings has lost most of that lobe; 0.3 keeps a visible
// silver lining against the light without leaving the lit side dark.
//
// Multiple scattering: single scattering alone leaves smoke of albedo 0.9
// several times darker than it looks (a thick, white, isotropic medium seen
// and lit head-on returns E / (8 pi) by single scattering against the E / pi
// a white surface returns, and multiple scattering brings it near the
// surface). The single-scattered light is scaled by kScatterGain = 8 so that
// the two match there: one number in place of the higher orders, which
// leaves thin smoke somewhat brighter than single scattering would.
//
// Sky: a uniform sky of radiance S (sky_color * sky_intensity) all around. A
// voxel scattering the whole sphere of it sends S times its scattering
// coefficient toward the camera, attenuated by the smoke above it: the
// optical depth over the next kSkyReachVoxels voxels straight up stands in
// for the mean over the sky's directions, because the smoke nearest above
// hides the most sky and the plumes wisp makes rise from below. A surface
// receives the sky through its upper hemisphere, a S (1 + n.y) / 2, with the
// same attenuation.
//
// Shadows: a voxel's and a surface's light is the transmittance toward the
// light through the smoke (when render.shadows, marched in steps of h/2),
// and none at all when a collider or the ground is in the way.
#include "render/lighting.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace wisp::render {

void Light::toward(Vec3 p, Vec3& l, float& dist, Vec3& arriving) const {
  if (!point) {
    l = -direction;
    dist = std::numeric_limits<float>::infinity();
    arriving = irradiance;
    return;
  }
  const Vec3 v = position - p;
  const float r2 = dot(v, v);
  dist = std::sqrt(r2);
  l = dist > 0 ? v / dist : Vec3{0, 1, 0};
  // Within 1 cm the falloff is held: a light inside the smoke is not infinite.
  arriving = irradiance * (1.0f / std::max(r2, 1e-4f));
}

Light make_light(const RenderDef& r) {
  Light light;
  light.point = r.light == LightType::point;
  light.direction = normalized(r.light_direction);
  light.position = r.light_position;
  light.irradiance = r.light_color * r.light_intensity;
  return light;
}

Lighting make_lighting(const RenderDef& r, const Medium& m, const SceneDef& scene) {
  Lighting lit;
  lit.light = make_light(r);
  lit.sky = r.sky_color * r.sky_intensity;
  lit.shadows = r.shadows;
  // The splatted field varies over the kernel's h (three voxels by default):
  // steps of h/2 resolve it, within one to two voxels.
  lit.shadow_step = std::clamp(0.5f * scene.solver.h(), m.voxel, 2.0f * m.voxel);
  return lit;
}

float light_visibility(const Lighting& lit, const Medium& m, const Surfaces& s, Vec3 p, Vec3 l, float dist) {
  if (blocked(s, p, l, dist)) return 0;
  if (!lit.shadows) return 1;
  return std::exp(-optical_depth(m, p, l, dist, lit.shadow_step, kOpaqueTau));
}

float sky_visibility(const Medium& m, Vec3 p) {
  const float reach = static_cast<float>(kSkyReachVoxels) * m.voxel;
  return std::exp(-optical_depth(m, p, Vec3{0, 1, 0}, reach, m.voxel, kOpaqueTau));
}

namespace {

// The grid voxel behind padded corner (i, j, k), or -1 on the border.
long grid_voxel(const VolumeGrid& g, int i, int j, int k) {
  if (i < 1 || j < 1 || k < 1 || i > g.nx || j > g.ny || k > g.nz) return -1;
  return static_cast<long>(g.index(i - 1, j - 1, k - 1));
}

InScatter voxel_source(const Medium& m, const VolumeGrid& g, const Lighting& lit, const Surfaces& s, int i, int j, int k) {
  InScatter out;
  const long v = grid_voxel(g, i, j, k);
  if (v < 0) return out;
  const std::size_t gi = static_cast<std::size_t>(v);
  const float sr = g.scatter_r[gi], sg = g.scatter_g[gi], sb = g.scatter_b[gi];
  if (sr <= 0 && sg <= 0 && sb <= 0) return out;
  // Half the voxel itself, then the reach above it.
  double tau_up = 0.5 * g.extinction[gi];
  const int top = std::min(g.ny, j + kSkyReachVoxels);  // grid rows j .. top-1 lie above this one (row j-1)
  for (int row = j; row < top; ++row) tau_up += g.extinction[g.index(i - 1, row, k - 1)];
  const float sky = static_cast<float>(std::exp(-tau_up * g.voxel));
  const Vec3 p = m.origin + Vec3{static_cast<float>(i), static_cast<float>(j), static_cast<float>(k)} * m.voxel;
  Vec3 l, arriving;
  float dist;
  lit.light.toward(p, l, dist, arriving);
  const Vec3 sun = arriving * (light_visibility(lit, m, s, p, l, dist) * kScatterGain / (4.0f * kPi));
  out.sun[0] = sr * sun.x;
  out.sun[1] = sg * sun.y;
  out.sun[2] = sb * sun.z;
  out.sky[0] = sr * sky * lit.sky.x;
  out.sky[1] = sg * sky * lit.sky.y;
  out.sky[2] = sb * sky * lit.sky.z;
  return out;
}

}  // namespace

void light_medium(Medium& m, const VolumeGrid& g, const Lighting& lit, const Surfaces& s, int threads) {
  if (m.empty()) return;
  if (g.scatter_r.size() != g.size() || g.scatter_g.size() != g.size() || g.scatter_b.size() != g.size()) return;
  const int bricks = m.bx * m.by * m.bz;
  // Each corner is lit once, by the brick it belongs to (its lower kBrick^3),
  // then copied into the upper layers its lower neighbours share. Every
  // corner's value depends on the corner alone: the same for any thread count.
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int b = 0; b < bricks; ++b) {
    const int32_t slot = m.slot[static_cast<std::size_t>(b)];
    if (slot < 0) continue;
    const int bi = b % m.bx, bj = (b / m.bx) % m.by, bk = b / (m.bx * m.by);
    InScatter* out = &m.source[static_cast<std::size_t>(slot) * kBrickCorners];
    for (int lk = 0; lk < kBrick; ++lk) {
      for (int lj = 0; lj < kBrick; ++lj) {
        for (int li = 0; li < kBrick; ++li) {
          out[Medium::corner_index(li, lj, lk)] =
              voxel_source(m, g, lit, s, bi * kBrick + li, bj * kBrick + lj, bk * kBrick + lk);
        }
      }
    }
  }
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads)
  for (int b = 0; b < bricks; ++b) {
    const int32_t slot = m.slot[static_cast<std::size_t>(b)];
    if (slot < 0) continue;
    const int bi = b % m.bx, bj = (b / m.bx) % m.by, bk = b / (m.bx * m.by);
    InScatter* out = &m.source[static_cast<std::size_t>(slot) * kBrickCorners];
    for (int lk = 0; lk < kCorners; ++lk) {
      for (int lj = 0; lj < kCorners; ++lj) {
        for (int li = 0; li < kCorners; ++li) {
          if (li < kBrick && lj < kBrick && lk < kBrick) continue;
          // The owner of a shared corner: the neighbour it is the lowest layer of.
          const int ci = bi * kBrick + li, cj = bj * kBrick + lj, ck = bk * kBrick + lk;
          const int oi = ci / kBrick, oj = cj / kBrick, ok = ck / kBrick;
          InScatter v;
          if (oi < m.bx && oj < m.by && ok < m.bz) {
            const int32_t owner = m.slot[m.brick_index(oi, oj, ok)];
            if (owner >= 0) {
              v = m.source[static_cast<std::size_t>(owner) * kBrickCorners +
                           Medium::corner_index(ci % kBrick, cj % kBrick, ck % kBrick)];
            }
          }
          out[Medium::corner_index(li, lj, lk)] = v;
        }
      }
    }
  }
}

}  // namespace wisp::render
