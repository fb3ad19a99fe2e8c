// The march: the ray clipped to the medium's box and to the nearest surface,
// cut into steps of render.step voxels, each with one sample at its jittered
// point. A step of length ds at extinction sigma and in-scattered radiance S
// adds T S (1 - exp(-sigma ds)) / sigma and multiplies the transmittance T by
// exp(-sigma ds) (Beer-Lambert, exact for a constant step), so a uniform slab
// gives exactly B exp(-tau) over a background B. The march stops when
// T < 1e-3: what is behind would change the pixel by less than its last bit.
//
// Collider surfaces are grey (kColliderAlbedo: the scene gives them no
// colour) and the ground is render.ground_color with a faint checker (10 %
// contrast, fading out where a square is smaller than a few pixels) to show
// its distance; both Lambertian (lighting.cpp).
#include "render/ray_march.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wisp::render {
namespace {

constexpr Vec3 kColliderAlbedo{0.55f, 0.56f, 0.58f};
constexpr float kCheckerContrast = 0.1f;
constexpr float kStopTransmittance = 1e-3f;

Vec3 mul(Vec3 a, Vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

Vec3 ground_albedo(const FrameSetup& f, Vec3 p, float t, Vec3 d) {
  const float sq = f.surfaces.ground_square;
  // A pixel's footprint on the ground: the distance over the focal length,
  // stretched by the grazing angle.
  const float footprint = t / f.camera.focal / std::max(std::abs(d.y), 1e-3f);
  const float contrast = kCheckerContrast * std::clamp(1.0f - 0.5f * footprint / sq, 0.0f, 1.0f);
  // Where the squares have faded out the point may be too far for an integer square index.
  if (!(contrast > 0)) return f.ground_color;
  const long ix = static_cast<long>(std::floor(p.x / sq)), iz = static_cast<long>(std::floor(p.z / sq));
  const float sign = ((ix + iz) & 1) != 0 ? -1.0f : 1.0f;
  return f.ground_color * (1.0f + sign * contrast);
}

Vec3 shade_surface(const FrameSetup& f, Vec3 o, Vec3 d, const SurfaceHit& hit) {
  const Vec3 p = o + d * hit.t;
  const Vec3 n = surface_normal(f.surfaces, hit, p, d);
  const Vec3 albedo = hit.collider < 0 ? ground_albedo(f, p, hit.t, d) : kColliderAlbedo;
  // Shadow rays leave from just off the surface, clear of the hit tolerance.
  const Vec3 q = p + n * (4.0f * f.surfaces.eps);
  const Lighting& lit = f.lighting;
  Vec3 l, arriving;
  float dist;
  lit.light.toward(q, l, dist, arriving);
  Vec3 lsum{0, 0, 0};
  const float cos_l = dot(n, l);
  if (cos_l > 0) lsum += arriving * (cos_l / kPi * light_visibility(lit, f.medium, f.surfaces, q, l, dist));
  lsum += lit.sky * (0.5f * (1.0f + n.y) * sky_visibility(f.medium, q));
  return mul(albedo, lsum);
}

}  // namespace

FrameSetup setup_frame(const VolumeGrid& grid, const SceneGeometry& geometry, const SceneDef& scene,
                       const RenderDef& render, int threads) {
  FrameSetup f;
  f.camera = resolve_camera(render.camera, scene.domain, render.width, render.height);
  f.medium = make_medium(grid);
  f.surfaces = make_surfaces(geometry, scene, render);
  f.lighting = make_lighting(render, f.medium, scene);
  f.background = render.background;
  f.ground_color = render.ground_color;
  f.step = render.step * f.medium.voxel;
  light_medium(f.medium, grid, f.lighting, f.surfaces, threads);
  return f;
}

Vec3 radiance(const FrameSetup& f, Vec3 o, Vec3 d, float jitter) {
  SurfaceHit hit;
  const bool surface = nearest_surface(f.surfaces, o, d, std::numeric_limits<float>::infinity(), hit);
  Vec3 L{0, 0, 0};
  float T = 1;
  const Medium& m = f.medium;
  float t0, t1;
  if (!m.empty() && clip_ray(m.lo, m.hi, o, d, t0, t1)) {
    if (surface) t1 = std::min(t1, hit.t);
    const Light& light = f.lighting.light;
    // A directional light meets every sample of the ray at the same angle.
    const float fixed_phase = light.point ? 0.0f : phase_hg(dot(light.direction, -d));
    for (int k = 0;; ++k) {
      const float a = t0 + static_cast<float>(k) * f.step;
      if (a >= t1) break;
      const float ds = std::min(f.step, t1 - a);
      const Vec3 p = o + d * (a + jitter * ds);
      const Cell c = locate(m, p);
      if (c.slot < 0) {
        k = skip_to(m, c, o, d, t0, f.step, k);
        continue;
      }
      const float sigma = sample_sigma(m, c);
      if (sigma <= 0) continue;
      const InScatter s = sample_source(m, c);
      const float ph = light.point ? phase_hg(dot(normalized(p - light.position), -d)) : fixed_phase;
      const float absorbed = -std::expm1(-sigma * ds);  // 1 - exp(-sigma ds), accurate for thin steps
      const float w = T * absorbed / sigma;
      L += Vec3{s.sun[0] * ph + s.sky[0], s.sun[1] * ph + s.sky[1], s.sun[2] * ph + s.sky[2]} * w;
      T *= 1.0f - absorbed;
      if (T < kStopTransmittance) return L;
    }
  }
  const Vec3 behind = surface ? shade_surface(f, o, d, hit) : f.background;
  return L + behind * T;
}

}  // namespace wisp::render
