#include "colliders/collider.h"

#include <algorithm>
#include <cmath>

namespace wisp {
namespace {

bool bounded(const Aabb& b) {
  constexpr float far = 1e37f;
  return !b.empty() && b.lo.x > -far && b.lo.y > -far && b.lo.z > -far && b.hi.x < far && b.hi.y < far && b.hi.z < far;
}

Vec3 corner(const Aabb& b, int k) {
  return {k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
}

// Where the collider's solid can be. A container's solid is everything
// outside it, and a plane's is unbounded.
Aabb posed_bounds(const Collider& c) {
  const Aabb rest = c.solid.bounds();
  if (c.sign < 0 || !bounded(rest)) return Aabb::everything();
  Aabb b;
  for (int k = 0; k < 8; ++k) b.add(c.to_world(corner(rest, k)));
  return b;
}

}  // namespace

Collider make_collider(const ColliderDef& def, Solid solid) {
  Collider c;
  c.solid = std::move(solid);
  c.material = def.material;
  c.motion = def.motion;
  c.pivot = def.motion.pivot;
  c.sign = def.role == ColliderRole::container ? -1.0f : 1.0f;
  c.moves = def.motion.moves();
  move_collider(c, 0.0);
  c.before = c.now;
  return c;
}

void move_collider(Collider& c, double t) {
  c.before = c.now;
  if (c.moves) c.now = motion_at(c.motion, t);
  c.bounds = posed_bounds(c);
}

float Collider::max_surface_speed(const MotionState& s) const {
  if (!moves) return 0;
  const Aabb rest = solid.bounds();
  // The farthest a surface point can be from the pivot: a corner of the rest bounds.
  float reach = 0;
  if (bounded(rest)) {
    for (int k = 0; k < 8; ++k) reach = std::max(reach, length(corner(rest, k) - pivot));
  }
  return length(s.velocity) + length(s.angular_velocity) * reach;
}

float exact_band(const SolverDef& solver) { return solver.support() + 0.5f * solver.particle_spacing; }

float collision_band(const SolverDef& solver) {
  return 0.5f * solver.particle_spacing + solver.support() + solver.h();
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

}  // namespace wisp
