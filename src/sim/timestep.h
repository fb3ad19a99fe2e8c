#pragma once
// Time-step limits shared by the solver and the scene estimate.

#include "wisp/scene.h"

namespace wisp {

// The largest stable step for speeds up to vmax (m/s) and accelerations up to
// amax (m/s^2; 0 = unknown): the smallest of time_step.max,
//   CFL:        cfl * h / (c + vmax), c = sqrt(stiffness) the sound speed
//   force:      0.25 sqrt(h / amax)
//   viscosity:  0.125 h^2 / nu         (explicit diffusion stability)
//   conduction: 0.125 h^2 / alpha
// or time_step.fixed when the step is fixed.
double stable_dt_bound(const SolverDef& solver, double vmax, double amax);

}  // namespace wisp
