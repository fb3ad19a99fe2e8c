// Stage: collisions. Particles are pushed out of colliders and the walls of a
// closed domain to a margin of half a spacing (the particle stands for a cube
// of that edge centred on it), with friction and
// restitution on the velocity (colliders/collider.h).
#include <algorithm>

#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

// One pair of walls on one axis.
inline void wall(float& x, float& vn, float& vt1, float& vt2, float lo, float hi, float friction,
                 float restitution) {
  const auto hit = [&](float sign) {
    Vec3 v = contact_velocity({vn, vt1, vt2}, {sign, 0, 0}, friction, restitution);
    vn = v.x; vt1 = v.y; vt2 = v.z;
  };
  if (x < lo) { x = lo; hit(1.0f); }
  if (x > hi) { x = hi; hit(-1.0f); }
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
    for (const Collider& c : colliders) resolve_contact(c, margin, x, v);
    if (closed) {
      wall(x.x, v.x, v.y, v.z, d.min.x + margin, d.max.x - margin, d.friction, d.restitution);
      wall(x.y, v.y, v.z, v.x, d.min.y + margin, d.max.y - margin, d.friction, d.restitution);
      wall(x.z, v.z, v.x, v.y, d.min.z + margin, d.max.z - margin, d.friction, d.restitution);
    }
    P.x[i] = x.x; P.y[i] = x.y; P.z[i] = x.z;
    P.vx[i] = v.x; P.vy[i] = v.y; P.vz[i] = v.z;
  }
}

}  // namespace wisp
