// Stage: collisions. Particles of the cells the grid stage marked
// (sim/collider_cells.h) are kept out of the colliders and the walls of a
// closed domain, to a margin of half a spacing (the particle stands for a
// cube of that edge centred on it), and feel the wall's material: friction and
// restitution on impact, roughness along it, its temperature, the aerosol it
// takes (deposition), and, for porous walls, passage with a loss and filtering.
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/rng.h"
#include "sim/collider_cells.h"
#include "sim/deposits.h"
#include "sim/mixture.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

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
constexpr float kTouch = 0.005f;   // of the margin: a swept particle this near the surface has reached it
constexpr int kTraceSteps = 64;

// What every particle's contacts read.
struct Context {
  const std::vector<Collider>& colliders;
  const DomainDef& domain;
  bool walls;  // the domain has a wall face
  float margin, spacing, eps, dt;
};

// One particle's state through its contacts.
struct Contact {
  Vec3 x, v;
  uint8_t passage = 0;     // collider index + 1 it is passing through, or 0
  uint32_t id = 0;
  // What it leaves on walls this step, as fractions of its aerosol, per
  // collider: stuck to the surface, and left in a porous wall it enters.
  Take takes[kTakeSlots];
  int take_count = 0;
  void take(std::size_t c, float deposit, float filtered) {
    int slot = 0;
    while (slot < take_count && takes[slot].collider != c + 1) ++slot;
    if (slot == take_count) {
      if (take_count == kTakeSlots) slot = kTakeSlots - 1;  // a third wall in one step shares the last slot
      else takes[take_count++] = {static_cast<uint8_t>(c + 1), 0, 0};
    }
    takes[slot].deposit += deposit;
    takes[slot].filtered += filtered;
  }
};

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

// Whether particle `id` finds porous collider c open: a fixed draw per
// particle and collider, so the passing fraction is the porosity however
// often a particle comes back.
bool finds_open(uint32_t id, std::size_t c, float porosity) {
  const uint64_t bits = mix64((static_cast<uint64_t>(id) << 16) ^ static_cast<uint64_t>(c) ^ 0x9e3779b97f4a7c15ull);
  return static_cast<float>(bits >> 40) * 0x1p-24f < porosity;
}

// Enters porous collider c, if the particle finds it open; the loss and the
// filtering apply once, on the way in.
bool enter_porous(const Collider& col, std::size_t c, Contact& k) {
  const MaterialDef& m = col.material;
  if (m.porosity <= 0 || !finds_open(k.id, c, m.porosity)) return false;
  k.passage = static_cast<uint8_t>(c + 1);
  const Vec3 vs = col.surface_velocity(k.x);
  k.v = vs + (k.v - vs) * (1.0f - m.pressure_loss);
  if (m.filtering > 0) k.take(c, 0, m.filtering);
  return true;
}

// The first point of the segment a -> b (rest frame) within `touch` of the
// surface, as the fraction of the way; sphere tracing, which never steps past
// a surface since the distance never exceeds the true one.
std::optional<float> first_touch(const Collider& col, Vec3 a, Vec3 b, float touch) {
  const Vec3 ab = b - a;
  const float len = length(ab);
  float t = 0;
  for (int step = 0; step < kTraceSteps; ++step) {
    const float d = col.sign * col.solid.distance(a + ab * t);
    if (d < touch) return t;
    t += d / len;
    if (t >= 1.0f) return std::nullopt;
  }
  return t;  // stopped short: as far as it is known to be free
}

// A particle that crossed a surface during the step, however thin the wall
// and however fast either moved, is put back where it met it.
void sweep(const Context& ctx, uint64_t mask, Vec3 x_old, Contact& k) {
  for (std::size_t c = 0; c < ctx.colliders.size(); ++c) {
    if (!collider_marked(mask, c) || k.passage == c + 1) continue;
    const Collider& col = ctx.colliders[c];
    const Vec3 a = col.to_rest(col.before, x_old), b = col.to_rest(k.x);
    const float db = col.sign * col.solid.distance(b);
    // The ball of radius db around b holds no surface; a path inside it crossed none.
    if (length(b - a) <= db) continue;
    if (col.sign * col.solid.distance(a) < 0) continue;  // it started inside: the passes push it out
    const std::optional<float> t = first_touch(col, a, b, kTouch * ctx.margin);
    if (!t || enter_porous(col, c, k)) continue;
    k.x = col.to_world(a + (b - a) * *t);
  }
}

// Returns true where the particle was in contact with anything.
bool place_outside(const Context& ctx, uint64_t mask, Contact& k) {
  bool touched = false;
  const bool walls = ctx.walls && ((mask >> kWallBit) & 1u);
  const DomainDef& d = ctx.domain;
  for (int pass = 0; pass < kMarginPasses + kOutsidePasses; ++pass) {
    const bool to_margin = pass < kMarginPasses;
    const float target = to_margin ? ctx.margin : kOutside * ctx.margin;
    const float within = to_margin ? (pass == 0 ? ctx.margin : kSettled * ctx.margin) : 0.0f;
    bool moved = false;
    for (std::size_t c = 0; c < ctx.colliders.size(); ++c) {
      if (!collider_marked(mask, c) || k.passage == c + 1) continue;
      const Collider& col = ctx.colliders[c];
      const float dist = col.distance(k.x);
      if (dist >= within) continue;
      if (pass == 0 && enter_porous(col, c, k)) continue;
      const Vec3 n = col.normal(k.x, ctx.eps);
      k.x += n * (target - dist);
      const Vec3 vs = col.surface_velocity(k.x);
      const Vec3 rel = k.v - vs;
      const float vn = dot(rel, n);
      if (pass == 0 && vn < 0 && col.material.deposition > 0) {
        // The share of the particle that reaches the wall this step carries
        // its share of the aerosol to it; `deposition` of that sticks.
        k.take(c, col.material.deposition * std::min(1.0f, -vn * ctx.dt / ctx.spacing), 0);
      }
      k.v = vs + contact_velocity(rel, n, col.material.friction, col.material.restitution);
      moved = true;
    }
    if (walls) {
      const float m = ctx.margin;
      moved |= wall(k.x.x, k.v.x, k.v.y, k.v.z, d.wall_lo(0) + m, d.wall_hi(0) - m, d.friction, d.restitution);
      moved |= wall(k.x.y, k.v.y, k.v.z, k.v.x, d.wall_lo(1) + m, d.wall_hi(1) - m, d.friction, d.restitution);
      moved |= wall(k.x.z, k.v.z, k.v.x, k.v.y, d.wall_lo(2) + m, d.wall_hi(2) - m, d.friction, d.restitution);
    }
    touched |= moved;
    if (!moved) {
      // Settled: outside everything by the margin, or (in the later passes)
      // outside everything at all.
      if (to_margin) break;
      bool inside = false;
      for (std::size_t c = 0; c < ctx.colliders.size(); ++c) {
        if (collider_marked(mask, c) && k.passage != c + 1) inside |= ctx.colliders[c].distance(k.x) < 0.0f;
      }
      if (!inside) break;
    }
  }
  return touched;
}

// In the contact layer (within a spacing of the surface): roughness slows the
// flow along the wall, and the wall exchanges heat.
// heat_capacity: J/K, of the gas the particle stands for.
void wall_layer(const Context& ctx, uint64_t mask, float heat_capacity, Contact& k, float& T) {
  for (std::size_t c = 0; c < ctx.colliders.size(); ++c) {
    if (!collider_marked(mask, c) || k.passage == c + 1) continue;
    const Collider& col = ctx.colliders[c];
    const MaterialDef& m = col.material;
    if (m.roughness <= 0 && m.heat_transfer <= 0) continue;
    if (col.distance(k.x) >= ctx.spacing) continue;
    if (m.roughness > 0) {
      // dv/dt = -(roughness / spacing) |v_t| v_t, a wall skin friction
      // (tau = rho C_f u^2 / 2 on the particle's face, C_f = 2 roughness),
      // integrated exactly over the step.
      const Vec3 n = col.normal(k.x, ctx.eps), vs = col.surface_velocity(k.x);
      const Vec3 rel = k.v - vs;
      const Vec3 vt = rel - n * dot(rel, n);
      const float slow = 1.0f / (1.0f + m.roughness * length(vt) * ctx.dt / ctx.spacing);
      k.v = vs + n * dot(rel, n) + vt * slow;
    }
    if (m.heat_transfer > 0) {
      // Newton cooling through the particle's face, A = spacing^2 of wall:
      // m c_p dT/dt = h A (T_w - T), exact over the step. The heat capacity is
      // the particle's own, not one from its SPH density, which is low beside
      // a wall or in a thin layer.
      const float rate = m.heat_transfer * ctx.spacing * ctx.spacing / heat_capacity;
      T = m.temperature + (T - m.temperature) * std::exp(-rate * ctx.dt);
    }
  }
}

// Takes `fraction` of particle i's aerosol out of it; returns the mass taken.
// Its gas keeps its own mass and composition.
float take_aerosol(const AerosolColumns& a, uint32_t i, float fraction) {
  float total = 0;
  for (float* f : a.aerosol) total += f[i];
  const float left = 1.0f - fraction * total;  // of the particle's mass
  if (total <= 0 || left <= 0) return 0.0f;
  const float taken = a.mass[i] * fraction * total;
  for (float* f : a.aerosol) f[i] *= (1.0f - fraction) / left;
  for (float* f : a.species) f[i] /= left;
  a.mass[i] *= left;
  return taken;
}

// Takes what the walls took out of particle i, and records each wall's share
// of it in `out` (kTakeSlots entries).
void leave_aerosol(const AerosolColumns& a, uint32_t i, const Contact& k, Take* out) {
  float deposit = 0, filtered = 0;
  for (int t = 0; t < k.take_count; ++t) {
    deposit += k.takes[t].deposit;
    filtered += k.takes[t].filtered;
  }
  const float stuck = deposit > 0 ? take_aerosol(a, i, std::min(deposit, 1.0f)) : 0.0f;
  const float kept = filtered > 0 ? take_aerosol(a, i, std::min(filtered, 1.0f)) : 0.0f;
  for (int t = 0; t < kTakeSlots; ++t) {
    const bool used = t < k.take_count;
    out[t] = {used ? k.takes[t].collider : uint8_t{0},
              used && deposit > 0 ? stuck * (k.takes[t].deposit / deposit) : 0.0f,
              used && filtered > 0 ? kept * (k.takes[t].filtered / filtered) : 0.0f};
  }
}

}  // namespace

void collide(WorldState& w, double dt_d) {
  for (Collider& c : w.colliders) move_collider(c, w.time + dt_d);
  if (w.collider_cells.marked.empty()) return;
  ParticleView P(w);
  StepScratch& s = w.scratch;
  const float spacing = w.scene.solver.particle_spacing;
  const auto dt = static_cast<float>(dt_d);
  const Context ctx{w.colliders, w.scene.domain, w.scene.domain.any_wall(), 0.5f * spacing,
                    spacing, 1e-3f * spacing, dt};
  const AerosolColumns aerosol = aerosol_columns(w);
  uint8_t* passage = w.particles.u8(w.passage).data();
  const Vec3 g = w.scene.ambient.gravity;
  const Vec3 down = length(g) > 0 ? normalized(g) : Vec3{};
  const std::vector<Mixture::Start>& start = w.mixture.start;

  for_marked_particles(w, [&](uint32_t i, uint64_t mask) {
    Contact k;
    k.x = {P.x[i], P.y[i], P.z[i]};
    k.v = {P.vx[i], P.vy[i], P.vz[i]};
    k.passage = passage[i];
    k.id = P.id[i];
    // Where it was at the start of the step (integrate_position moved it by
    // its velocity plus its aerosol's settling slip).
    const Vec3 x_old = k.x - (k.v + down * P.settling[i]) * dt;
    if (k.passage && ctx.colliders[k.passage - 1u].distance(k.x) > ctx.margin) k.passage = 0;  // through, or back out
    sweep(ctx, mask, x_old, k);
    place_outside(ctx, mask, k);
    float T = P.T[i];
    wall_layer(ctx, mask, P.m[i] * w.physical_mass * start[P.comp[i]].heat_capacity, k, T);
    leave_aerosol(aerosol, i, k, &s.takes[kTakeSlots * static_cast<std::size_t>(i)]);
    P.x[i] = k.x.x; P.y[i] = k.x.y; P.z[i] = k.x.z;
    P.vx[i] = k.v.x; P.vy[i] = k.v.y; P.vz[i] = k.v.z;
    P.T[i] = T;
    passage[i] = k.passage;
  });
  record_deposits(w);
}

}  // namespace wisp
