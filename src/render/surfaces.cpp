// Sphere tracing (Hart 1996): from a point, a step as long as the distance to
// the nearest surface cannot cross it. The collider distances are exact
// outside primitives and lower bounds for their combinations (colliders/
// solid.h), so the march never steps through a surface; it stops within
// `eps` of one. A point inside a solid counts as a hit at once: a ray that
// starts in an obstacle sees nothing past it.
#include "render/surfaces.h"

#include <algorithm>
#include <cmath>

#include "render/medium.h"

namespace wisp::render {
namespace {

// Past this many steps a ray grazing a surface counts as a miss: the
// picture loses a pixel of silhouette rather than the frame its time.
constexpr int kMaxSteps = 256;

// A round checker size near an eighth of the domain's width: 1, 2 or 5 times a power of ten.
float nice_square(float extent) {
  const float target = std::max(extent / 8.0f, 1e-6f);
  const float decade = std::pow(10.0f, std::floor(std::log10(target)));
  for (const float m : {1.0f, 2.0f, 5.0f}) {
    if (m * decade >= target * 0.75f) return m * decade;
  }
  return 10.0f * decade;
}

// The first t in [t0, t1] where collider c's distance falls below eps.
bool trace(const Surfaces& s, std::size_t c, Vec3 o, Vec3 d, float t0, float t1, float& t_hit) {
  float t = t0;
  for (int it = 0; it < kMaxSteps && t <= t1; ++it) {
    const float dist = s.geometry->distance(c, o + d * t);
    if (dist < s.eps) {
      t_hit = t;
      return true;
    }
    t += dist;
  }
  return false;
}

// A container is drawn cut away, as if of clear glass: the ray goes through
// the wall facing the camera and stops at the one behind what it holds,
// seen from inside. The march inside steps by the distance to the wall, but
// at most s.inside_step: a union deep inside reports its band, not the
// distance, which could step through the far wall.
bool trace_far_wall(const Surfaces& s, std::size_t c, Vec3 o, Vec3 d, float t0, float t1, float& t_hit) {
  float t;
  if (!trace(s, c, o, d, t0, t1, t)) return false;
  t += 2 * s.eps;
  for (int it = 0; it < 4 * kMaxSteps && t <= t1; ++it) {
    const float dist = s.geometry->distance(c, o + d * t);
    if (dist > -s.eps) {
      t_hit = t;
      return true;
    }
    t += std::clamp(-dist, s.eps, s.inside_step);
  }
  return false;
}

// The ray's parameter where it meets the ground from above, or infinity.
float ground_t(const Surfaces& s, Vec3 o, Vec3 d) {
  if (!s.ground || o.y <= s.ground_y || d.y >= 0) return std::numeric_limits<float>::infinity();
  return (s.ground_y - o.y) / d.y;
}

}  // namespace

Surfaces make_surfaces(const SceneGeometry& geometry, const SceneDef& scene, const RenderDef& render) {
  Surfaces s;
  s.geometry = &geometry;
  const Vec3 ext = scene.domain.max - scene.domain.min;
  const Vec3 clip_lo = scene.domain.min - ext * 0.5f, clip_hi = scene.domain.max + ext * 0.5f;
  s.bounds.resize(geometry.size());
  for (std::size_t c = 0; c < geometry.size(); ++c) {
    geometry.bounds(c, clip_lo, clip_hi, s.bounds[c].lo, s.bounds[c].hi);
    // A little slack: a surface on the box's face must be inside it to be hit.
    const Vec3 pad = (s.bounds[c].hi - s.bounds[c].lo) * 1e-3f + Vec3{1e-5f, 1e-5f, 1e-5f};
    s.bounds[c].lo -= pad;
    s.bounds[c].hi += pad;
  }
  s.ground = render.ground;
  s.ground_y = scene.domain.min.y;
  s.ground_square = nice_square(std::max(ext.x, ext.z));
  // About a ten-thousandth of the scene: below any feature a collider has at render sizes.
  s.eps = 1e-4f * length(ext);
  s.inside_step = 0.25f * scene.solver.particle_spacing;
  return s;
}

bool nearest_surface(const Surfaces& s, Vec3 o, Vec3 d, float t_max, SurfaceHit& hit) {
  hit = SurfaceHit{};
  const float tg = ground_t(s, o, d);
  if (tg <= t_max) hit.t = tg;  // an infinite tg is a miss: hit.t stays infinite
  for (std::size_t c = 0; c < s.bounds.size(); ++c) {
    float t0, t1;
    if (!clip_ray(s.bounds[c].lo, s.bounds[c].hi, o, d, t0, t1)) continue;
    t1 = std::min({t1, t_max, hit.t});
    if (t0 > t1) continue;
    float t;
    const bool found = s.geometry->container(c) ? trace_far_wall(s, c, o, d, t0, t1, t) : trace(s, c, o, d, t0, t1, t);
    if (found && t < hit.t) {
      hit.t = t;
      hit.collider = static_cast<int>(c);
    }
  }
  return std::isfinite(hit.t) && hit.t <= t_max;
}

bool blocked(const Surfaces& s, Vec3 o, Vec3 d, float t_max) {
  const float tg = ground_t(s, o, d);
  if (std::isfinite(tg) && tg <= t_max) return true;
  for (std::size_t c = 0; c < s.bounds.size(); ++c) {
    // Clear glass: a container lets the light through to what it holds.
    if (s.geometry->container(c)) continue;
    float t0, t1;
    if (!clip_ray(s.bounds[c].lo, s.bounds[c].hi, o, d, t0, t1)) continue;
    t1 = std::min(t1, t_max);
    float t;
    if (t0 <= t1 && trace(s, c, o, d, t0, t1, t)) return true;
  }
  return false;
}

Vec3 surface_normal(const Surfaces& s, const SurfaceHit& hit, Vec3 p, Vec3 d) {
  Vec3 n = hit.collider < 0 ? Vec3{0, 1, 0} : s.geometry->normal(static_cast<std::size_t>(hit.collider), p);
  if (dot(n, d) > 0) n = -n;
  return n;
}

}  // namespace wisp::render
