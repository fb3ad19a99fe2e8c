// The adaptive time step. |v|max includes the speed emitters give new
// particles, since they appear during the step.
#include "sim/timestep.h"

#include <algorithm>
#include <cmath>

#include "sim/stages.h"
#include "sim/world_state.h"

namespace wisp {

double stable_dt_bound(const SolverDef& sv, double vmax, double amax) {
  if (!sv.time_step.adaptive) return sv.time_step.fixed;
  const double h = sv.h();
  double dt = sv.time_step.max;
  // WCSPH must resolve its sound speed sqrt(stiffness); dfsph only the flow.
  const double sound = sv.pressure_solver == PressureSolver::dfsph ? 0.0 : std::sqrt(static_cast<double>(sv.stiffness));
  if (sound + vmax > 0) dt = std::min(dt, sv.time_step.cfl * h / (sound + vmax));
  if (amax > 0) dt = std::min(dt, 0.25 * std::sqrt(h / amax));
  if (sv.viscosity > 0) dt = std::min(dt, 0.125 * h * h / sv.viscosity);
  if (sv.thermal_diffusivity > 0) dt = std::min(dt, 0.125 * h * h / sv.thermal_diffusivity);
  if (sv.mixing_diffusivity > 0) dt = std::min(dt, 0.125 * h * h / sv.mixing_diffusivity);
  return dt;
}

double stable_dt(const WorldState& w) {
  const auto& P = w.particles;
  const auto& c = P.core();
  const float* vx = P.f32(c.vx).data();
  const float* vy = P.f32(c.vy).data();
  const float* vz = P.f32(c.vz).data();
  const auto n = static_cast<int64_t>(P.size());
  float v2max = 0;
#pragma omp parallel for schedule(static) reduction(max : v2max)
  for (int64_t i = 0; i < n; ++i) v2max = std::max(v2max, vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]);
  double vmax = std::sqrt(v2max);
  for (const EmitterDef& e : w.scene.emitters) {
    vmax = std::max(vmax, static_cast<double>(length(e.velocity) + e.velocity_jitter));
  }
  // A moving wall must not travel more than a particle may in a step, or it
  // could sweep past particles; keyframes may speed up within the step, so
  // the speed a step ahead counts too.
  for (const Collider& col : w.colliders) {
    if (!col.moves) continue;
    const MotionState ahead = motion_at(col.motion, w.time + w.scene.solver.time_step.max);
    vmax = std::max({vmax, static_cast<double>(col.max_surface_speed(col.now)),
                     static_cast<double>(col.max_surface_speed(ahead))});
  }
  double dt = stable_dt_bound(w.scene.solver, vmax, w.max_accel);
  // A pair conducts with the solver's diffusivity plus its compositions' own.
  if (w.scene.solver.time_step.adaptive && !w.mixture.conduction.empty()) {
    const double h = w.scene.solver.h();
    const double most = *std::max_element(w.mixture.conduction.begin(), w.mixture.conduction.end());
    if (most > 0) dt = std::min(dt, 0.125 * h * h / most);
  }
  return dt;
}

}  // namespace wisp
