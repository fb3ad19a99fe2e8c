// Stage: collisions. Particles are pushed out of colliders and the walls of a
// closed domain to a margin of half a spacing (the particle stands for a cube
// of that edge centred on it), with friction and restitution on the velocity
// (colliders/collider.h).
#include <algorithm>

#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

// One pair of walls on one axis; true where the particle was outside them.
inline bool wall(float& x, float& vn, float& vt1, float& vt2, float lo, float hi, float friction,
                 float restitution) {
  const auto hit = [&](float sign) {
    Vec3 v = contact_velocity({vn, vt1, vt2}, {sign, 0, 0}, friction, restitution);
    vn = v.x; vt1 = v.y; vt2 = v.z;
  };
  if (x < lo) { x = lo; hit(1.0f); return true; }
  if (x > hi) { x = hi; hit(-1.0f); return true; }
  return false;
}

// Pushing a particle out of one solid can push it into another, or through a
// closed wall, where solids meet or overlap. Repeated passes settle it where
// the fluid region is (alternating projections converge on a convex corner);
// the last passes ask only that it be outside every solid, for gaps narrower
// than the margin. After the first pass a particle counts as in contact only
// when it is 1% of the margin nearer than that, so that one just placed at the
// margin (give or take rounding) is not placed again.
constexpr int kMarginPasses = 6;
constexpr int kOutsidePasses = 6;
constexpr float kSettled = 0.99f;
constexpr float kOutside = 0.01f;  // of the margin: where the last passes place a particle

// Returns true where the particle was in contact with anything.
bool place_outside(const std::vector<Collider>& colliders, const DomainDef& d, bool closed, float margin, Vec3& x,
                   Vec3& v) {
  bool touched = false;
  for (int pass = 0; pass < kMarginPasses + kOutsidePasses; ++pass) {
    const bool to_margin = pass < kMarginPasses;
    const float target = to_margin ? margin : kOutside * margin;
    const float within = to_margin ? (pass == 0 ? margin : kSettled * margin) : 0.0f;
    bool moved = false;
    for (const Collider& c : colliders) moved |= resolve_contact(c, target, within, x, v);
    if (closed) {
      moved |= wall(x.x, v.x, v.y, v.z, d.min.x + margin, d.max.x - margin, d.friction, d.restitution);
      moved |= wall(x.y, v.y, v.z, v.x, d.min.y + margin, d.max.y - margin, d.friction, d.restitution);
      moved |= wall(x.z, v.z, v.x, v.y, d.min.z + margin, d.max.z - margin, d.friction, d.restitution);
    }
    touched |= moved;
    if (!moved) {
      // Settled: outside everything by the margin, or (in the later passes)
      // outside everything at all.
      if (to_margin) break;
      bool inside = false;
      for (const Collider& c : colliders) inside |= signed_distance(c.shape, x) < 0.0f;
      if (!inside) break;
    }
  }
  return touched;
}

}  // namespace

void collide(WorldState& w) {
  ParticleView P(w);
  const DomainDef& d = w.scene.domain;
  const float margin = 0.5f * w.scene.solver.particle_spacing;
  const bool closed = d.boundary == Boundary::closed;
  const std::vector<Collider>& colliders = w.colliders;
  if (!closed && colliders.empty()) return;

#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < P.n; ++i) {
    Vec3 x{P.x[i], P.y[i], P.z[i]}, v{P.vx[i], P.vy[i], P.vz[i]};
    place_outside(colliders, d, closed, margin, x, v);
    P.x[i] = x.x; P.y[i] = x.y; P.z[i] = x.z;
    P.vx[i] = v.x; P.vy[i] = v.y; P.vz[i] = v.z;
  }
}

}  // namespace wisp
