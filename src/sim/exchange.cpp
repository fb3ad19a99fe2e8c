// Composition rates (part of the forces stage) and their integration (part
// of the integrate stage): how the mass fractions of sim/mixture.h change.
//   Mixing: the fractions diffuse between neighbours with
//     solver.mixing_diffusivity D, in the antisymmetric form of heat
//     conduction (physics/heat_conduction.h), m_i dX_i/dt = sum_j D (m_i V_j
//     + m_j V_i) F_ij (X_i - X_j), so every species' and aerosol's total mass
//     sum m X is conserved by the exchange.
//   Evaporation: aerosol turns into its vapour species at its rate; water
//     droplets instead relax toward saturation at the particle's
//     temperature, condensing from supersaturated vapour and evaporating
//     into dry air, at their composition's evaporation_rate.
//   Entrainment of ambient air is sim/entrain.cpp.
#include <algorithm>
#include <cmath>
#include <vector>

#include "wisp/gas.h"
#include "core/simd.h"
#include "physics/heat_conduction.h"
#include "physics/viscosity.h"
#include "sim/pair_loop.h"
#include "sim/solve_lists.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

struct Fractions {
  std::vector<float*> x;    // X_k per particle
  std::vector<float*> rate; // dX_k/dt per particle
};

Fractions fractions(WorldState& w) {
  Fractions f;
  for (std::size_t k = 0; k < w.mixture.fraction_count(); ++k) {
    f.x.push_back(w.particles.f32(w.mixture.fraction(k)).data());
    f.rate.push_back(w.scratch.dfraction[k].data());
  }
  return f;
}

// The coefficient of each neighbour is found for a lane's worth at once and
// each fraction's differences summed in lanes (fixed order, as the forces),
// so that the loop runs as vectors: walked one neighbour at a time it was a
// tenth of an air-mode step.
WISP_VECTOR_CLONES NeighbourCount exchange_range(WorldState& w, const Fractions& f, uint32_t lo, uint32_t hi,
                                                 std::vector<uint32_t>& nbr) {
  ParticleView P(w);
  const CubicSpline K = w.kernel;
  const float D = w.scene.solver.mixing_diffusivity, eps_h2 = 0.01f * K.h * K.h;
  const std::size_t nf = f.x.size();
  std::vector<float> acc(nf * kLanes);
  for_step_neighbours(w, lo, hi, nbr, [&](uint32_t i, const uint32_t* list, uint32_t, uint32_t padded) __attribute__((always_inline)) {
    std::fill(acc.begin(), acc.end(), 0.0f);
    const float xi = P.x[i], yi = P.y[i], zi = P.z[i], mi = P.m[i], vi = P.inv_delta[i];
    for (uint32_t b = 0; b < padded; b += kLanes) {
      // Zero for i itself and the padding (r = 0).
      float c[kLanes];
#pragma omp simd
      for (uint32_t l = 0; l < kLanes; ++l) {
        const uint32_t j = list[b + l];
        const float dx = xi - P.x[j], dy = yi - P.y[j], dz = zi - P.z[j];
        const float r2 = dx * dx + dy * dy + dz * dz;
        c[l] = conduction_coefficient(D, mi, vi, P.m[j], P.inv_delta[j]) *
               morris_f(r2, K.grad_factor(std::sqrt(r2)), eps_h2);
      }
      for (std::size_t k = 0; k < nf; ++k) {
        const float* x = f.x[k];
        const float own = x[i];
        float* lane = &acc[k * kLanes];
#pragma omp simd
        for (uint32_t l = 0; l < kLanes; ++l) lane[l] += c[l] * (own - x[list[b + l]]);
      }
    }
    for (std::size_t k = 0; k < nf; ++k) {
      const float* lane = &acc[k * kLanes];
      float sum = lane[0];
      for (uint32_t l = 1; l < kLanes; ++l) sum += lane[l];
      f.rate[k][i] = sum / mi;
    }
  });
  return {};
}

}  // namespace

void composition_rates(WorldState& w) {
  const Mixture& mx = w.mixture;
  if (!mx.fractions_change) return;
  const Fractions f = fractions(w);
  const std::size_t nf = f.x.size(), ns = mx.species.size();
  const auto n = static_cast<uint32_t>(w.particles.size());
  if (mx.mixes && w.scene.solver.mixing_diffusivity > 0) {
    on_owned(w, [&](uint32_t lo, uint32_t hi, std::vector<uint32_t>& nbr) {
      return exchange_range(w, f, lo, hi, nbr);
    });
  } else {
    for (std::size_t k = 0; k < nf; ++k) std::fill(f.rate[k], f.rate[k] + n, 0.0f);
  }

  ParticleView P(w);
  const float pressure = w.scene.ambient.pressure;
#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < n; ++i) {
    // Water: the vapour beyond saturation at the particle's temperature
    // condenses, and droplets evaporate while the gas is below it, each at
    // its aerosol's rate. The fraction Y_v - Y_sat is of the particle's mass.
    float excess = 0, water = 0;
    if (mx.condenses_into[P.comp[i]] >= 0) {
      float aerosol = 0;
      for (std::size_t a = 0; a < mx.aerosols.size(); ++a) {
        aerosol += f.x[ns + a][i];
        if (mx.aerosols[a].saturates) water += std::max(f.x[ns + a][i], 0.0f);
      }
      const float gas = std::max(1.0f - aerosol, 1e-6f);
      const float vapour = std::max(f.x[static_cast<std::size_t>(mx.water)][i], 0.0f);
      const float y = std::min(vapour / gas, 0.999f);
      const float mv = static_cast<float>(find_gas_species("H2O")->molar_mass);
      const float other = (1.0f - y) / std::max(1.0f / P.molar_mass[i] - y / mv, 1e-6f);
      excess = vapour - gas * water_saturation_fraction(P.T[i], pressure, other);
    }
    for (std::size_t a = 0; a < mx.aerosols.size(); ++a) {
      const Mixture::Aerosol& ae = mx.aerosols[a];
      if (ae.evaporation_rate <= 0) continue;
      const float own = f.x[ns + a][i];
      float r;  // condensation rate, > 0 from vapour into this aerosol
      if (ae.saturates) {
        const bool into = mx.condenses_into[P.comp[i]] == static_cast<int>(a);
        const float share = excess > 0 ? (into ? excess : 0.0f) : (water > 0 ? excess * own / water : 0.0f);
        r = ae.evaporation_rate * std::max(share, -own);
      } else {
        r = -ae.evaporation_rate * own;
      }
      f.rate[ns + a][i] += r;
      f.rate[static_cast<std::size_t>(ae.evaporates_to)][i] -= r;
    }
  }
}

void integrate_composition(WorldState& w, double dt_d) {
  if (!w.mixture.fractions_change) return;
  const Fractions f = fractions(w);
  const auto dt = static_cast<float>(dt_d);
  const auto n = static_cast<uint32_t>(w.particles.size());
  for (std::size_t k = 0; k < f.x.size(); ++k) {
    float* x = f.x[k];
    const float* r = f.rate[k];
#pragma omp parallel for schedule(static)
    for (uint32_t i = 0; i < n; ++i) x[i] += r[i] * dt;
  }
  update_mixture_state(w, 0, n);
}

}  // namespace wisp
