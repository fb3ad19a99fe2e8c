// Stage: accelerations and dT/dt. Pair terms from the neighbours (pressure,
// viscosity, heat conduction, vorticity confinement), then the terms each
// particle gets from its own state (buoyancy, drag, vorticity damping,
// turbulence, cooling).
#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/buoyancy.h"
#include "physics/cooling.h"
#include "physics/drag.h"
#include "physics/pressure.h"
#include "physics/turbulence.h"
#include "physics/vorticity.h"
#include "sim/cell_average.h"
#include "sim/pair_terms.h"
#include "sim/pair_loop.h"
#include "sim/solve_lists.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

WISP_VECTOR_CLONES NeighbourCount forces_range(WorldState& w, uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
  ParticleView P(w);
  const SolverDef& sv = w.scene.solver;
  const CubicSpline K = w.kernel;
  const PairConstants pc{sv.viscosity, 0.01f * K.h * K.h};
  auto side = [&P](uint32_t j) __attribute__((always_inline)) {
    return PairSide{P.inv_delta[j], P.p_d2[j], P.m[j], P.vx[j], P.vy[j], P.vz[j], P.T[j], P.wmag[j], P.alpha[j]};
  };
  for_step_neighbours(
      w, lo, hi, nbr, [&](uint32_t i, const uint32_t* list, uint32_t, uint32_t padded) __attribute__((always_inline)) {
        const float xi = P.x[i], yi = P.y[i], zi = P.z[i];
        const PairSide pi = side(i);
        // Particle i itself is in the list (and pads it): its terms are zero.
        float ax[kLanes] = {}, ay[kLanes] = {}, az[kLanes] = {}, dT[kLanes] = {};
        float ex[kLanes] = {}, ey[kLanes] = {}, ez[kLanes] = {};
        for (uint32_t b = 0; b < padded; b += kLanes) {
#pragma omp simd
          for (uint32_t l = 0; l < kLanes; ++l) {
            const uint32_t j = list[b + l];
            const float dx = xi - P.x[j], dy = yi - P.y[j], dz = zi - P.z[j];
            const float r2 = dx * dx + dy * dy + dz * dz;
            add_force_pair(pc, pi, side(j), 1.0f, dx, dy, dz, r2, K.grad_factor(std::sqrt(r2)), ax[l], ay[l],
                           az[l], dT[l], ex[l], ey[l], ez[l]);
          }
        }
        const ForceSums sum{sum_lanes(ax), sum_lanes(ay), sum_lanes(az), sum_lanes(dT),
                            sum_lanes(ex), sum_lanes(ey), sum_lanes(ez)};
        finish_forces(P, i, sum, sv.vorticity_confinement, K.h);
      });
  return {};
}

void pair_forces_exact(WorldState& w) {
  on_owned(w, [&w](uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) { return forces_range(w, lo, hi, nbr); });
}

// Buoyancy from each particle's ideal-gas density, drag, vorticity damping,
// turbulence, and cooling at its composition's rate.
void body_forces(WorldState& w) {
  ParticleView P(w);
  const SolverDef& sv = w.scene.solver;
  const AmbientDef& amb = w.scene.ambient;
  const std::vector<Mixture::Start>& start = w.mixture.start;
  const double t = w.time;
  add_turbulence(sv.turbulence, t, P.n, P.x, P.y, P.z, P.ax, P.ay, P.az);
  float amax = 0;
#pragma omp parallel for schedule(static) reduction(max : amax)
  for (uint32_t i = 0; i < P.n; ++i) {
    const Vec3 v{P.vx[i], P.vy[i], P.vz[i]};
    Vec3 a{P.ax[i], P.ay[i], P.az[i]};
    const float ratio = ambient_over_parcel_density(P.molar_mass[i], P.T[i], P.loading[i], amb.temperature);
    a += buoyancy_acceleration(amb.gravity, ratio, sv.buoyancy_scale);
    a += drag_acceleration(v, amb.wind, sv.drag);
    a += vorticity_damping(v, amb.wind, P.wmag[i], sv.damping);
    P.ax[i] = a.x; P.ay[i] = a.y; P.az[i] = a.z;
    P.dT[i] += cooling_rate(P.T[i], amb.temperature, start[P.comp[i]].cooling_rate);
    if (i >= w.own_begin && i < w.own_end) amax = std::max(amax, dot(a, a));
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
  composition_rates(w);
  body_forces(w);
}

}  // namespace wisp
