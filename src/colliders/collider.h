#pragma once
// Colliders as signed distance fields over a closed set of shape types,
// dispatched by a switch rather than virtual calls (the collide stage calls
// this per particle). The containers issue extends the set (meshes, CSG,
// shells, motion) behind the same two functions.

#include "wisp/scene.h"
#include "wisp/vec3.h"

namespace wisp {

struct Collider {
  ShapeDef shape;
  float friction = 0.3f;
  float restitution = 0.0f;
};

// Distance from p to the surface, negative inside the solid.
float signed_distance(const ShapeDef& shape, Vec3 p);
// Unit normal pointing out of the solid, at the surface point nearest p.
Vec3 outward_normal(const ShapeDef& shape, Vec3 p);

// Resolves a contact: a particle nearer the surface than `within` is moved to
// `margin` outside it, and its velocity split into a normal part (reflected
// with restitution) and a tangential part (slowed by Coulomb friction against
// the normal impulse). Returns true where the particle was in contact.
bool resolve_contact(const Collider& c, float margin, float within, Vec3& p, Vec3& v);

// The velocity response alone, for a contact with unit normal n (pointing into
// the fluid); shared by colliders and the domain walls.
Vec3 contact_velocity(Vec3 v, Vec3 n, float friction, float restitution);

}  // namespace wisp
