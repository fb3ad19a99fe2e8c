#pragma once
// A collider at run time: its compiled solid, material and motion, and where
// it is now. Queries take world points; the solid is evaluated in its rest
// frame, so a moving collider costs one pose transform per query. Everything
// here is a plain struct and free functions (the collide stage calls them per
// particle): no virtual calls.

#include "colliders/motion.h"
#include "colliders/solid.h"
#include "wisp/scene.h"

namespace wisp {

struct Collider {
  Solid solid;
  MaterialDef material;
  MotionDef motion;
  Vec3 pivot{0, 0, 0};
  float sign = 1;        // +1 obstacle (fluid outside), -1 container (fluid inside)
  bool moves = false;
  MotionState now;       // pose at the current time
  MotionState before;    // pose at the start of the step being resolved
  Aabb bounds;           // of the solid, world, at the current pose (Aabb::everything() when unbounded)

  Vec3 to_rest(Vec3 x) const { return moves ? to_rest(now, x) : x; }
  Vec3 to_rest(const MotionState& s, Vec3 x) const {
    return pivot + rotate(conjugate(s.rotation), x - pivot - s.translation);
  }
  Vec3 to_world(Vec3 rest) const {
    return moves ? pivot + now.translation + rotate(now.rotation, rest - pivot) : rest;
  }
  // Signed distance to the fluid region's edge: negative where the fluid may not be.
  float distance(Vec3 x) const { return sign * solid.distance(to_rest(x)); }
  // Unit normal pointing into the fluid.
  Vec3 normal(Vec3 x, float eps) const {
    const Vec3 n = solid.normal(to_rest(x), eps) * sign;
    return moves ? rotate(now.rotation, n) : n;
  }
  Vec3 surface_velocity(Vec3 x) const {
    return now.velocity + cross(now.angular_velocity, x - pivot - now.translation);
  }
  // The fastest any point of the collider's surface moves at pose s, m/s (for the time step).
  float max_surface_speed(const MotionState& s) const;
};

Collider make_collider(const ColliderDef& def, Solid solid);
// Moves the collider to time t; the pose it had becomes `before`.
void move_collider(Collider& c, double t);

// How far from a collider's surface particles are tested against it (m): the
// contact margin, the kernel support (for the boundary density) and what a
// particle can move in a step, with room to spare.
float collision_band(const SolverDef& solver);
// How far from a surface its distance must be exact (m): the kernel support,
// for the wall density, and half a spacing more. Mesh fields are exact to
// here and a lower bound beyond, which is all culling and sweeping need.
float exact_band(const SolverDef& solver);

// The velocity response to a contact with unit normal n (pointing into the
// fluid), for velocity v relative to the surface: the normal part reflected
// with restitution, the tangential part slowed by Coulomb friction against the
// normal impulse (never reversed). Shared by colliders and the domain walls.
Vec3 contact_velocity(Vec3 v, Vec3 n, float friction, float restitution);

}  // namespace wisp
