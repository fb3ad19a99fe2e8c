// Stage: emission. Continuous emitters owe rate * (overlap of the step with
// [start, stop)) particles; the fraction left over carries to the next step, so
// the count is exact in the long run. Bursts fill their shape once, in the step
// that contains their start time.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "sim/air.h"
#include "sim/emitter_shapes.h"
#include "sim/deposits.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

// The collider p lies inside, or -1.
int inside_collider(const WorldState& w, Vec3 p) {
  for (std::size_t c = 0; c < w.colliders.size(); ++c) {
    if (w.colliders[c].distance(p) < 0.0f) return static_cast<int>(c);
  }
  return -1;
}

// Particles that would start inside a solid are left out: pushed out, a
// whole burst's worth would pile up on the surface at once and blow apart.
void warn_inside(WorldState& w, std::size_t emitter, EmitterState& st, std::size_t left_out, std::size_t of,
                 int collider) {
  if (left_out == 0 || st.warned_inside) return;
  st.warned_inside = true;
  const bool burst = w.scene.emitters[emitter].mode == EmitMode::burst;
  const std::string what = burst ? "fills its shape with" : fmt::format("placed at t = {:.4g} s", w.time);
  w.warnings.push_back(fmt::format(
      "/emitters/{}: {} of the {} particles it {} lie inside collider {} (/colliders/{}) and were left out{}", emitter,
      left_out, of, what, collider, collider,
      burst ? "" : "; it leaves out every particle it places inside a collider from now on"));
}

void append(WorldState& w, std::size_t emitter, EmitterState& st, std::vector<Vec3>& where) {
  const EmitterDef& e = w.scene.emitters[emitter];
  where.resize(room_for(w, where.size(), "emission"));
  if (where.empty()) return;
  Particles& P = w.particles;
  const std::size_t first = P.size();
  P.resize(first + where.size());
  ParticleView V(w);
  const Mixture& mx = w.mixture;
  const Mixture::Start& start = mx.start[static_cast<std::size_t>(e.composition)];
  std::vector<float*> fraction;
  for (std::size_t k = 0; k < mx.fraction_count(); ++k) fraction.push_back(P.f32(mx.fraction(k)).data());
  const float jitter_radius = e.position_jitter * w.scene.solver.particle_spacing;
  std::size_t i = first;
  std::size_t left_out = 0;
  int collider = -1;
  for (std::size_t k = 0; k < where.size(); ++k) {
    const Vec3 x = where[k] + sample_ball(jitter_radius, st.rng);
    const Vec3 v = e.velocity + sample_ball(e.velocity_jitter, st.rng);
    if (const int c = inside_collider(w, x); c >= 0) {
      ++left_out;
      if (collider < 0) collider = c;
      continue;
    }
    V.x[i] = x.x; V.y[i] = x.y; V.z[i] = x.z;
    V.vx[i] = v.x; V.vy[i] = v.y; V.vz[i] = v.z;
    V.m[i] = st.mass;
    V.rho[i] = st.mass * w.rest_number_density;
    V.p[i] = 0;
    V.T[i] = e.temperature;
    V.age[i] = 0;
    V.lifetime[i] = e.lifetime;
    V.comp[i] = static_cast<uint8_t>(e.composition);
    V.id[i] = w.next_id++;
    for (std::size_t f = 0; f < fraction.size(); ++f) fraction[f][i] = start.fractions[f];
    V.molar_mass[i] = start.molar_mass;
    V.loading[i] = start.loading;
    V.settling[i] = start.settling_speed;
    V.visibility[i] = visibility(0.0f, e.lifetime, start.fade_in, start.fade_out);
    ++i;
  }
  P.resize(i);
  if (!mx.aerosols.empty()) {
    for (std::size_t k = first; k < i; ++k) w.aerosol.emitted += aerosol_mass(w, k);
  }
  warn_inside(w, emitter, st, left_out, where.size(), collider);
}

void fire_burst(WorldState& w, std::size_t emitter, EmitterState& st, std::vector<Vec3>& where) {
  // In air mode the burst takes the place of the air in its shape.
  clear_air_in(w, w.scene.emitters[emitter].shape);
  // Spread over processes, each cleared its own: the others' count again.
  if (w.part && !w.replicated_all && w.air >= 0) {
    const std::size_t own = w.building_share ? w.particles.size() : std::min(w.particles.size(), w.replicated_from);
    w.alive_elsewhere = static_cast<std::size_t>(w.part->sum(static_cast<uint64_t>(own))) - own;
  }
  // In air mode the points a collider takes from the air are left out, and
  // those inside it are told of as append() tells of its own.
  std::size_t in_solids = 0;
  int solid = -1;
  if (w.air >= 0) {
    std::vector<Vec3> taken;
    air_burst_points(w, w.scene.emitters[emitter].shape, where, taken);
    for (const Vec3& x : taken) {
      if (const int c = inside_collider(w, x); c >= 0) {
        ++in_solids;
        if (solid < 0) solid = c;
      }
    }
  } else {
    lattice_points(w.scene.emitters[emitter].shape, w.scene.solver.particle_spacing, where);
  }
  const std::size_t drawn = where.size() + in_solids;
  // More than solver.max_particles allows: every (n / room)-th lattice point,
  // spread evenly through the shape, not its first rows (a slab at one end).
  const std::size_t limit = w.scene.solver.max_particles, alive = w.particles.size() + w.alive_elsewhere;
  const std::size_t room = alive >= limit ? 0 : std::min(where.size(), limit - alive);
  if (room < where.size()) {
    const std::size_t n = where.size();
    for (std::size_t k = 0; k < room; ++k) where[k] = where[k * n / room];
    where.resize(room);
    if (!w.particle_limit_reached) {
      w.particle_limit_reached = true;
      w.warnings.push_back(fmt::format(
          "/emitters/{}: its burst at t = {:.4g} s fills its shape with {} particles, and {} were alive: only {} fit "
          "under solver.max_particles ({}), taken evenly through the shape; no more particles are made while the "
          "limit is reached (raise solver.max_particles, or coarsen solver.particle_spacing)",
          emitter, w.time, n, alive, room, limit));
    }
  }
  const std::size_t before = w.particles.size();
  append(w, emitter, st, where);
  warn_inside(w, emitter, st, in_solids, drawn, solid);
  st.fired = true;
  if (w.building_share && w.part->rank() != w.part->size() - 1) {
    // The last process keeps the burst, after its air, where one process has
    // it; every process drew it, so that the emitter's stream is the same.
    w.alive_elsewhere += w.particles.size() - before;
    w.particles.resize(before);
  }
}

}  // namespace

std::size_t room_for(WorldState& w, std::size_t wanted, const char* what) {
  // Spread over processes, every process's (sim/world_state.h: alive_elsewhere).
  const std::size_t limit = w.scene.solver.max_particles, alive = w.particles.size() + w.alive_elsewhere;
  const std::size_t room = alive >= limit ? 0 : std::min(wanted, limit - alive);
  if (room < wanted && !w.particle_limit_reached) {
    w.particle_limit_reached = true;
    w.warnings.push_back(fmt::format(
        "{} stopped at t = {:.4g} s: {} particles alive reach solver.max_particles ({}); the run goes on with "
        "no new particles while it stays there (raise solver.max_particles, or coarsen solver.particle_spacing)",
        what, w.time, alive, limit));
  }
  return room;
}

void emit_initial(WorldState& w) {
  std::vector<Vec3>& where = w.emit_points;
  for (std::size_t k = 0; k < w.scene.emitters.size(); ++k) {
    const EmitterDef& e = w.scene.emitters[k];
    if (e.mode == EmitMode::burst && e.start <= 0.0) fire_burst(w, k, w.emitters[k], where);
  }
}

void emit(WorldState& w, double dt) {
  std::vector<Vec3>& where = w.emit_points;
  const double t0 = w.time, t1 = w.time + dt;
  for (std::size_t k = 0; k < w.scene.emitters.size(); ++k) {
    const EmitterDef& e = w.scene.emitters[k];
    EmitterState& st = w.emitters[k];
    if (e.mode == EmitMode::burst) {
      if (!st.fired && e.start < t1) fire_burst(w, k, st, where);
      continue;
    }
    const double overlap = std::min(t1, e.stop) - std::max(t0, e.start);
    if (overlap <= 0) continue;
    st.carry += static_cast<double>(e.rate) * overlap;
    const double whole = std::floor(st.carry);
    st.carry -= whole;
    where.resize(static_cast<std::size_t>(whole));
    for (auto& p : where) p = sample_shape(e.shape, st.rng);
    append(w, k, st, where);
  }
}

}  // namespace wisp
