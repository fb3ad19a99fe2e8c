#pragma once
// Ideal-gas mixtures (physics.md section 2). A parcel of gas of molar mass M
// carrying an aerosol mass loading phi (kg aerosol per kg gas) at ambient
// pressure p has density
//   rho_p = p M / (R T) (1 + phi),
// and the ambient air rho_a = p M_air / (R T_a). The molar mass of a mixture
// of mass fractions Y_k is 1 / M = sum_k Y_k / M_k.

#include <algorithm>
#include <cmath>
#include <span>
#include <string_view>

namespace wisp {

constexpr double kGasConstant = 8.314462618;  // J/(mol K), CODATA 2018
constexpr double kMolarMassAir = 0.028965;    // kg/mol, dry air (physics.md)

constexpr double kHeatCapacityAir = 1007.0;  // J/(kg K), dry air at 300 K (Incropera & DeWitt, Table A.4)

struct GasSpecies {
  std::string_view name;
  double molar_mass;        // kg/mol
  double heat_capacity;     // J/(kg K), c_p of the gas at 300 K
  std::string_view source;
};

// The species a composition's gas can name. Molar masses from the IUPAC 2013
// standard atomic weights (as tabulated by the NIST Chemistry WebBook); c_p
// of the gas at 300 K and 1 atm from Incropera & DeWitt, Fundamentals of Heat
// and Mass Transfer, Table A.4, and for water vapour the NIST WebBook's
// ideal-gas value (33.6 J/(mol K)). The glycol vapours have no value in
// either: they take air's, and are a small share of a fog's gas.
inline std::span<const GasSpecies> gas_species() {
  static constexpr GasSpecies table[] = {
      {"air", kMolarMassAir, kHeatCapacityAir, "dry air, physics.md (ISO 2533 standard atmosphere)"},
      {"CO2", 0.0440095, 851.0, "carbon dioxide, NIST Chemistry WebBook"},
      {"H2O", 0.0180153, 1865.0, "water vapour, NIST Chemistry WebBook"},
      {"N2", 0.0280134, 1041.0, "nitrogen, NIST Chemistry WebBook"},
      {"O2", 0.0319988, 920.0, "oxygen, NIST Chemistry WebBook"},
      {"propylene_glycol", 0.0760950, kHeatCapacityAir, "C3H8O2, NIST Chemistry WebBook"},
      {"triethylene_glycol", 0.1501730, kHeatCapacityAir, "C6H14O4, NIST Chemistry WebBook"},
      {"glycerol", 0.0920938, kHeatCapacityAir, "C3H8O3, NIST Chemistry WebBook"},
  };
  return table;
}

inline const GasSpecies* find_gas_species(std::string_view name) {
  for (const GasSpecies& s : gas_species()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

// kg/m^3.
inline double ideal_gas_density(double pressure, double molar_mass, double temperature, double loading) {
  return pressure * molar_mass / (kGasConstant * temperature) * (1.0 + loading);
}

// rho_a / rho_p for a parcel of molar mass M, temperature T and loading phi
// in air at T_a (the pressure cancels). Written so that air (M = M_air,
// phi = 0) gives T / T_a.
inline float ambient_over_parcel_density(float molar_mass, float temperature, float loading,
                                         float ambient_temperature) {
  return (static_cast<float>(kMolarMassAir) * temperature) /
         (molar_mass * ambient_temperature * (1.0f + loading));
}

// Saturation vapour pressure of water over liquid (Pa) at T (K). From the
// triple point up: Wagner & Pruss (1993), the IAPWS-95 auxiliary equation
// (Wagner & Pruss 2002, eq. 2.5), within 0.03% of IAPWS-95 up to the critical
// point (101.418 kPa at 100 C); beyond it, the critical pressure. Below the
// triple point, over supercooled water: Murphy & Koop (2005), eq. 10, valid
// down to 123 K. The two meet within 1e-7 at 273.16 K.
inline float water_saturation_pressure(float temperature) {
  const double T = temperature;
  if (T < 273.16) {
    const double lnT = std::log(T);
    return static_cast<float>(std::exp(54.842763 - 6763.22 / T - 4.210 * lnT + 0.000367 * T +
                                       std::tanh(0.0415 * (T - 218.8)) *
                                           (53.878 - 1331.22 / T - 9.44523 * lnT + 0.014025 * T)));
  }
  constexpr double Tc = 647.096, pc = 22.064e6;  // K, Pa
  const double t = std::min(T, Tc);
  const double tau = 1.0 - t / Tc;
  const double st = std::sqrt(tau);
  const double tau3 = tau * tau * tau;
  const double sum = tau * (-7.85951783 + st * 1.84408259) + tau3 * (-11.7866497 + st * 22.6807411) +
                     tau3 * tau * (-15.9618719 + tau3 * st * 1.80122502);
  return static_cast<float>(pc * std::exp(Tc / t * sum));
}

// The mass fraction of water vapour in a gas at saturation, at pressure p,
// when the rest of the gas has molar mass other_molar_mass.
inline float water_saturation_fraction(float temperature, float pressure, float other_molar_mass) {
  const float x = std::min(1.0f, water_saturation_pressure(temperature) / pressure);  // mole fraction
  const auto mv = static_cast<float>(0.0180153);
  return x * mv / (x * mv + (1.0f - x) * other_molar_mass);
}

}  // namespace wisp
