#include "colliders/collider.h"

#include <algorithm>
#include <cmath>

namespace wisp {
namespace {

float box_distance(const ShapeDef& b, Vec3 p) {
  const Vec3 half = b.size * 0.5f;
  const Vec3 d{std::abs(p.x - b.center.x) - half.x, std::abs(p.y - b.center.y) - half.y,
               std::abs(p.z - b.center.z) - half.z};
  const Vec3 outside = cwise_max(d, Vec3{});
  const float inside = std::min(std::max(d.x, std::max(d.y, d.z)), 0.0f);
  return length(outside) + inside;
}

}  // namespace

float signed_distance(const ShapeDef& s, Vec3 p) {
  switch (s.type) {
    case ShapeType::plane: return dot(p - s.center, s.normal);
    case ShapeType::sphere: return length(p - s.center) - s.radius;
    case ShapeType::box: return box_distance(s, p);
    case ShapeType::point:
    case ShapeType::disc: return length(p - s.center);  // not solids; never colliders
  }
  return 0.0f;
}

Vec3 outward_normal(const ShapeDef& s, Vec3 p) {
  switch (s.type) {
    case ShapeType::plane: return s.normal;
    case ShapeType::sphere: {
      const Vec3 n = normalized(p - s.center);
      return n == Vec3{} ? Vec3{0, 1, 0} : n;
    }
    case ShapeType::box: {
      // Central differences of the distance: exact on faces, a smooth blend at
      // edges and corners.
      const float e = 1e-4f * std::max(std::max(s.size.x, s.size.y), std::max(s.size.z, 1e-3f));
      const Vec3 g{box_distance(s, p + Vec3{e, 0, 0}) - box_distance(s, p - Vec3{e, 0, 0}),
                   box_distance(s, p + Vec3{0, e, 0}) - box_distance(s, p - Vec3{0, e, 0}),
                   box_distance(s, p + Vec3{0, 0, e}) - box_distance(s, p - Vec3{0, 0, e})};
      const Vec3 n = normalized(g);
      return n == Vec3{} ? Vec3{0, 1, 0} : n;
    }
    case ShapeType::point:
    case ShapeType::disc: return normalized(p - s.center);
  }
  return {0, 1, 0};
}

Vec3 contact_velocity(Vec3 v, Vec3 n, float friction, float restitution) {
  const float vn = dot(v, n);
  if (vn >= 0.0f) return v;  // already separating
  Vec3 vt = v - n * vn;
  // Coulomb: the tangential speed drops by friction times the normal speed
  // change, and never reverses.
  const float dvn = (1.0f + restitution) * -vn;
  const float vt_len = length(vt);
  if (vt_len > 0.0f) vt *= std::max(0.0f, 1.0f - friction * dvn / vt_len);
  return vt - n * (restitution * vn);
}

bool resolve_contact(const Collider& c, float margin, float within, Vec3& p, Vec3& v) {
  const float d = signed_distance(c.shape, p);
  if (d >= within) return false;
  const Vec3 n = outward_normal(c.shape, p);
  p += n * (margin - d);
  v = contact_velocity(v, n, c.friction, c.restitution);
  return true;
}

}  // namespace wisp
