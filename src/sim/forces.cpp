// Stage: accelerations and dT/dt. Pair terms from the neighbours (pressure,
// viscosity, heat conduction, vorticity confinement), then the terms each
// particle gets from its own state (buoyancy, drag, vorticity damping,
// turbulence, cooling).
#include <algorithm>
#include <cmath>

#include "physics/buoyancy.h"
#include "physics/cooling.h"
#include "physics/drag.h"
#include "physics/heat_conduction.h"
#include "physics/pressure.h"
#include "physics/turbulence.h"
#include "physics/viscosity.h"
#include "physics/vorticity.h"
#include "sim/cell_average.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

void pair_forces_exact(WorldState& w) {
  ParticleView P(w);
  const SolverDef& sv = w.scene.solver;
  const CubicSpline K = w.kernel;
  const float m = w.mass, h = K.h, eps_h2 = 0.01f * h * h;
  const float nu = sv.viscosity, alpha = sv.thermal_diffusivity;
  const float epsilon = sv.vorticity_confinement;
  const Grid& g = w.grid;

#pragma omp parallel for schedule(dynamic, 64)
  for (uint32_t i = 0; i < P.n; ++i) {
    const float inv_rho_i = 1.0f / P.rho[i];
    const float pf_i = pressure_factor(P.p[i], P.rho[i]);
    const float vxi = P.vx[i], vyi = P.vy[i], vzi = P.vz[i], Ti = P.T[i], wi = P.wmag[i];
    float ax = 0, ay = 0, az = 0, dT = 0, ex = 0, ey = 0, ez = 0;
    for_each_neighbour(g, P.x, P.y, P.z, i, K.support2,
                       [&](uint32_t j, float dx, float dy, float dz, float r2) {
                         if (j == i) return;
                         const float r = std::sqrt(r2);
                         const float gf = K.grad_factor(r);  // grad W_ij = d * gf
                         const float inv_rho_j = 1.0f / P.rho[j];
                         // Pressure (symmetric form).
                         const float sp = -m * (pf_i + pressure_factor(P.p[j], P.rho[j])) * gf;
                         ax += sp * dx; ay += sp * dy; az += sp * dz;
                         // Viscosity and heat (Morris / Cleary-Monaghan).
                         const float F = morris_f(r2, gf, eps_h2);
                         const float sv_ = viscosity_coefficient(m, nu, inv_rho_i, inv_rho_j) * F;
                         ax += sv_ * (vxi - P.vx[j]);
                         ay += sv_ * (vyi - P.vy[j]);
                         az += sv_ * (vzi - P.vz[j]);
                         dT += conduction_coefficient(m, alpha, inv_rho_i, inv_rho_j) * F * (Ti - P.T[j]);
                         // grad |omega|.
                         const float se = m * inv_rho_j * (P.wmag[j] - wi) * gf;
                         ex += se * dx; ey += se * dy; ez += se * dz;
                       });
    const Vec3 a_vc = confinement_acceleration({ex, ey, ez}, {P.wx[i], P.wy[i], P.wz[i]}, epsilon, h);
    P.ax[i] = ax + a_vc.x;
    P.ay[i] = ay + a_vc.y;
    P.az[i] = az + a_vc.z;
    P.dT[i] = dT;
  }
}

void body_forces(WorldState& w) {
  ParticleView P(w);
  const SolverDef& sv = w.scene.solver;
  const AmbientDef& amb = w.scene.ambient;
  const double t = w.time;
  float amax = 0;
#pragma omp parallel for schedule(static) reduction(max : amax)
  for (uint32_t i = 0; i < P.n; ++i) {
    const Vec3 v{P.vx[i], P.vy[i], P.vz[i]};
    Vec3 a{P.ax[i], P.ay[i], P.az[i]};
    a += buoyancy_acceleration(amb.gravity, P.T[i], amb.temperature, sv.buoyancy_scale);
    a += drag_acceleration(v, amb.wind, sv.drag);
    a += vorticity_damping(v, amb.wind, P.wmag[i], sv.damping);
    a += turbulence_acceleration(sv.turbulence, {P.x[i], P.y[i], P.z[i]}, t);
    P.ax[i] = a.x; P.ay[i] = a.y; P.az[i] = a.z;
    P.dT[i] += cooling_rate(P.T[i], amb.temperature, sv.cooling_rate);
    amax = std::max(amax, dot(a, a));
  }
  w.max_accel = std::sqrt(amax);
}

}  // namespace

void compute_forces(WorldState& w) {
  if (w.scene.solver.neighbours == NeighbourMode::cell_average) {
    cell_average_forces(w);
  } else {
    pair_forces_exact(w);
  }
  body_forces(w);
}

}  // namespace wisp
