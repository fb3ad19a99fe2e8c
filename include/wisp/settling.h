#pragma once
// Settling (slip) speed of an aerosol relative to the gas around it
// (physics.md section 3), at that gas's temperature T and pressure p.
//
// The gas: Sutherland's viscosity and the mean free path that scales with T
// and p (Hinds 1999, eqs. 2.25-2.28):
//   mu(T)       = 1.458e-6 T^1.5 / (T + 110.4)               Pa s
//   lambda(T,p) = 66 nm (101325 / p) (T / 293.15) (1 + 110/293.15) / (1 + 110/T)
// The drop: the Cunningham slip correction
//   C_c = 1 + Kn (1.257 + 0.4 exp(-1.1 / Kn)),  Kn = 2 lambda / d,
// and the drag of Schiller & Naumann (1933), C_D = 24/Re (1 + 0.15 Re^0.687),
// applied at every Reynolds number Re = rho_a v d / mu, so the speed is
// continuous in the diameter (it tends to Stokes' law as Re -> 0: 0.6% below
// it at Re = 0.01). The weight, less the gas's buoyancy, balances the drag:
//   v (1 + 0.15 Re(v)^0.687) = v_Stokes = (rho_s - rho_a) g d^2 C_c / (18 mu).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "wisp/gas.h"

namespace wisp {

constexpr double kReferenceTemperature = 293.15;  // K, Hinds's reference state
constexpr double kReferencePressure = 101325.0;   // Pa
constexpr double kReferenceMeanFreePath = 66e-9;  // m, air at 293.15 K and 1 atm (Hinds 1999, eq. 2.25)
constexpr double kSutherlandConstant = 110.4;     // K, air's viscosity
constexpr double kMeanFreePathConstant = 110.0;   // K, as Hinds's eq. 2.28 writes it

// Pa s, air at temperature T (K), Sutherland's law.
inline double air_viscosity(double temperature) {
  return 1.458e-6 * temperature * std::sqrt(temperature) / (temperature + kSutherlandConstant);
}

// m, the mean free path of air at temperature T (K) and pressure p (Pa).
inline double air_mean_free_path(double temperature, double pressure) {
  return kReferenceMeanFreePath * (kReferencePressure / pressure) * (temperature / kReferenceTemperature) *
         (1.0 + kMeanFreePathConstant / kReferenceTemperature) / (1.0 + kMeanFreePathConstant / temperature);
}

struct AirProperties {
  double density = 1.204;           // kg/m^3
  double viscosity = 1.81e-5;       // Pa s
  double mean_free_path = 66e-9;    // m
};

// Air at temperature T (K) and pressure p (Pa).
inline AirProperties air_at(double temperature, double pressure) {
  return {ideal_gas_density(pressure, kMolarMassAir, temperature, 0.0), air_viscosity(temperature),
          air_mean_free_path(temperature, pressure)};
}

inline double cunningham_correction(double diameter, double mean_free_path) {
  const double kn = 2.0 * mean_free_path / diameter;
  return 1.0 + kn * (1.257 + 0.4 * std::exp(-1.1 / kn));
}

// m/s, for gravity of magnitude g (m/s^2). Zero for an aerosol no denser
// than the air.
inline double stokes_settling_speed(double diameter, double particle_density, double g, const AirProperties& air) {
  if (particle_density <= air.density || diameter <= 0) return 0.0;
  return (particle_density - air.density) * g * diameter * diameter *
         cunningham_correction(diameter, air.mean_free_path) / (18.0 * air.viscosity);
}

inline double particle_reynolds(double speed, double diameter, const AirProperties& air) {
  return air.density * speed * diameter / air.viscosity;
}

inline double settling_speed(double diameter, double particle_density, double g, const AirProperties& air) {
  const double stokes = stokes_settling_speed(diameter, particle_density, g, air);
  if (stokes <= 0) return 0.0;
  // v (1 + 0.15 Re(v)^0.687) grows with v: bisect on [0, stokes] to a
  // double's resolution.
  double lo = 0.0, hi = stokes;
  for (int k = 0; k < 64; ++k) {
    const double v = 0.5 * (lo + hi);
    const double f = v * (1.0 + 0.15 * std::pow(particle_reynolds(v, diameter, air), 0.687));
    (f < stokes ? lo : hi) = v;
  }
  return 0.5 * (lo + hi);
}

// One aerosol's settling speed against the temperature of the gas around it,
// at one pressure: tabulated every kelvin from kLowest to kHighest and read
// by linear interpolation (within 1e-5 of the formula), so the step looks up
// rather than solves. Temperatures beyond the ends read the end values.
class SettlingTable {
 public:
  static constexpr float kLowest = 50.0f;     // K
  static constexpr float kHighest = 4000.0f;  // K

  SettlingTable() = default;
  SettlingTable(double diameter, double particle_density, double g, double pressure) {
    const auto n = static_cast<std::size_t>(kHighest - kLowest) + 1;
    speed_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double t = kLowest + static_cast<double>(k);
      speed_[k] = static_cast<float>(settling_speed(diameter, particle_density, g, air_at(t, pressure)));
    }
  }

  // m/s in gas at temperature T (K).
  float at(float temperature) const {
    if (speed_.empty()) return 0.0f;
    const float u = std::clamp(temperature, kLowest, kHighest) - kLowest;
    const auto k = std::min(static_cast<std::size_t>(u), speed_.size() - 2);
    const float f = u - static_cast<float>(k);
    return speed_[k] + f * (speed_[k + 1] - speed_[k]);
  }

 private:
  std::vector<float> speed_;
};

}  // namespace wisp
