#pragma once
// Settling (slip) speed of an aerosol relative to the gas (physics.md
// section 3). Stokes' law with the Cunningham slip correction,
//   v_s = (rho_s - rho_a) g d^2 C_c / (18 mu),
//   C_c = 1 + Kn (1.257 + 0.4 exp(-1.1 / Kn)),  Kn = 2 lambda / d,
// while the particle Reynolds number Re = rho_a v_s d / mu is at most 1;
// beyond that the Schiller-Naumann drag C_D = 24/Re (1 + 0.15 Re^0.687),
// whose balance with the particle's weight gives
//   v_s (1 + 0.15 Re^0.687) = the Stokes speed,
// solved for v_s. (The two laws differ by 15% at Re = 1, where the change
// is made; physics.md draws the line there.)

#include <cmath>

namespace wisp {

struct AirProperties {
  double density = 1.204;           // kg/m^3 (293.15 K, 101325 Pa)
  double viscosity = 1.81e-5;       // Pa s at 293 K (physics.md)
  double mean_free_path = 68e-9;    // m at 293 K (physics.md)
};

inline double cunningham_correction(double diameter, double mean_free_path) {
  const double kn = 2.0 * mean_free_path / diameter;
  return 1.0 + kn * (1.257 + 0.4 * std::exp(-1.1 / kn));
}

// m/s, for standard gravity magnitude g (m/s^2). Zero for an aerosol no
// denser than the air.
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
  if (particle_reynolds(stokes, diameter, air) <= 1.0) return stokes;
  // v (1 + 0.15 Re(v)^0.687) grows with v: bisect on [0, stokes].
  double lo = 0.0, hi = stokes;
  for (int k = 0; k < 200; ++k) {
    const double v = 0.5 * (lo + hi);
    const double f = v * (1.0 + 0.15 * std::pow(particle_reynolds(v, diameter, air), 0.687));
    (f < stokes ? lo : hi) = v;
  }
  return 0.5 * (lo + hi);
}

}  // namespace wisp
