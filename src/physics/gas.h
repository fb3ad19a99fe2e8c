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

struct GasSpecies {
  std::string_view name;
  double molar_mass;        // kg/mol
  std::string_view source;
};

// The species a composition's gas can name. Molar masses from the IUPAC 2013
// standard atomic weights (as tabulated by the NIST Chemistry WebBook).
inline std::span<const GasSpecies> gas_species() {
  static constexpr GasSpecies table[] = {
      {"air", kMolarMassAir, "dry air, physics.md (ISO 2533 standard atmosphere)"},
      {"CO2", 0.0440095, "carbon dioxide, NIST Chemistry WebBook"},
      {"H2O", 0.0180153, "water vapour, NIST Chemistry WebBook"},
      {"N2", 0.0280134, "nitrogen, NIST Chemistry WebBook"},
      {"O2", 0.0319988, "oxygen, NIST Chemistry WebBook"},
      {"propylene_glycol", 0.0760950, "C3H8O2, NIST Chemistry WebBook"},
      {"triethylene_glycol", 0.1501730, "C6H14O4, NIST Chemistry WebBook"},
      {"glycerol", 0.0920938, "C3H8O3, NIST Chemistry WebBook"},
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

// Saturation vapour pressure of water (Pa) at T (K), Magnus form of Alduchov
// & Eskridge (1996): within 0.4% of the Goff-Gratch values from -40 to 50 C,
// and 103 kPa at the boiling point.
inline float water_saturation_pressure(float temperature) {
  const float c = temperature - 273.15f;
  return 610.94f * std::exp(17.625f * c / (c + 243.04f));
}

// The mass fraction of water vapour in a gas at saturation, at pressure p,
// when the rest of the gas has molar mass other_molar_mass.
inline float water_saturation_fraction(float temperature, float pressure, float other_molar_mass) {
  const float x = std::min(1.0f, water_saturation_pressure(temperature) / pressure);  // mole fraction
  const auto mv = static_cast<float>(0.0180153);
  return x * mv / (x * mv + (1.0f - x) * other_molar_mass);
}

}  // namespace wisp
