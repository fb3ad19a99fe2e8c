#include "sim/mixture.h"

#include <algorithm>
#include <cmath>

#include "wisp/gas.h"
#include "wisp/settling.h"
#include "sim/world_state.h"

namespace wisp {
namespace {

int species_index(const Mixture& m, const std::string& name) {
  for (std::size_t k = 0; k < m.species.size(); ++k) {
    if (m.species[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

int add_species(Mixture& m, const std::string& name, float molar_mass, Particles& P) {
  if (const int k = species_index(m, name); k >= 0) return k;
  m.species.push_back({name, molar_mass, P.add("Y_" + name, AttrType::f32, true)});
  return static_cast<int>(m.species.size()) - 1;
}

float species_molar_mass(const CompositionDef& c, const std::string& name) {
  if (const GasSpecies* g = find_gas_species(name)) return static_cast<float>(g->molar_mass);
  return c.molar_mass;  // "<composition>_gas"
}

// A "<composition>_gas" of a molar mass given in the scene has no tabulated
// heat capacity: it takes air's.
double species_heat_capacity(const std::string& name) {
  if (const GasSpecies* g = find_gas_species(name)) return g->heat_capacity;
  return kHeatCapacityAir;
}

bool evaporates(const CompositionDef& c) { return c.aerosol.evaporation_rate > 0; }

// A composition has aerosol if it starts with some, or can condense some.
bool has_aerosol(const CompositionDef& c) { return c.aerosol.loading > 0 || evaporates(c); }

}  // namespace

Mixture make_mixture(const SceneDef& scene, Particles& P) {
  Mixture m;
  m.mass = P.add("mass", AttrType::f32, true);
  m.molar_mass = P.add("molar_mass", AttrType::f32, true);
  m.loading = P.add("loading", AttrType::f32, true);
  m.visibility = P.add("visibility", AttrType::f32, true);
  m.settling = P.add("settling_speed", AttrType::f32, false);

  bool entrains = false;
  for (const CompositionDef& c : scene.compositions) {
    for (const SpeciesFraction& f : c.species) add_species(m, f.species, species_molar_mass(c, f.species), P);
    if (evaporates(c)) {
      const std::string& to = c.aerosol.evaporates_to;
      add_species(m, to, static_cast<float>(find_gas_species(to)->molar_mass), P);
    }
    entrains = entrains || c.entrainment > 0;
  }
  // Entrainment relaxes toward air, which must then be a species.
  if (entrains) add_species(m, "air", static_cast<float>(kMolarMassAir), P);
  m.air = species_index(m, "air");

  const double g = length(scene.ambient.gravity);
  const double pressure = scene.ambient.pressure;
  for (std::size_t k = 0; k < scene.compositions.size(); ++k) {
    const CompositionDef& c = scene.compositions[k];
    if (!has_aerosol(c)) continue;
    const int to = evaporates(c) ? species_index(m, c.aerosol.evaporates_to) : -1;
    m.aerosols.push_back({static_cast<int>(k), P.add("aerosol_" + c.name, AttrType::f32, true),
                          SettlingTable(c.aerosol.diameter, c.aerosol.density, g, pressure),
                          evaporates(c) ? c.aerosol.evaporation_rate : 0.0f, to,
                          evaporates(c) && c.aerosol.evaporates_to == "H2O"});
  }

  for (std::size_t k = 0; k < scene.compositions.size(); ++k) {
    const CompositionDef& c = scene.compositions[k];
    Mixture::Start s{};
    s.fractions.assign(m.fraction_count(), 0.0f);
    const float phi = c.aerosol.loading;
    const float aerosol = phi / (1.0f + phi), gas = 1.0f - aerosol;
    double inv_m = 0, cp = 0;
    for (const SpeciesFraction& f : c.species) {
      s.fractions[static_cast<std::size_t>(species_index(m, f.species))] += f.mass_fraction * gas;
      inv_m += f.mass_fraction / species_molar_mass(c, f.species);
      cp += f.mass_fraction * species_heat_capacity(f.species);
    }
    s.heat_capacity = static_cast<float>(cp);
    s.settling_speed = 0;
    for (std::size_t a = 0; a < m.aerosols.size(); ++a) {
      if (m.aerosols[a].composition != static_cast<int>(k)) continue;
      s.fractions[m.species.size() + a] = aerosol;
      s.settling_speed = m.aerosols[a].settling.at(c.temperature > 0 ? c.temperature : scene.ambient.temperature);
    }
    s.molar_mass = static_cast<float>(1.0 / inv_m);
    s.loading = phi;
    // A scene built in code rather than loaded may leave the rate to the solver.
    s.cooling_rate = c.cooling_rate >= 0 ? c.cooling_rate : scene.solver.cooling_rate;
    s.thermal_diffusivity = c.thermal_diffusivity;
    s.entrainment = c.entrainment;
    s.fade_in = c.fade_in;
    s.fade_out = c.fade_out;
    s.not_air = 1.0f;
    for (const SpeciesFraction& f : c.species) {
      if (f.species == "air") s.not_air -= f.mass_fraction * gas;
    }
    const float ta = scene.ambient.temperature;
    s.anomaly = std::abs(1.0f - ambient_over_parcel_density(s.molar_mass, c.temperature > 0 ? c.temperature : ta,
                                                            phi, ta));
    m.start.push_back(std::move(s));
    m.conduction.push_back(scene.solver.thermal_diffusivity + c.thermal_diffusivity);
    m.fractions_change = m.fractions_change || evaporates(c) || c.entrainment > 0;
  }
  m.water = species_index(m, "H2O");
  int first_water = -1;
  for (std::size_t a = 0; a < m.aerosols.size(); ++a) {
    if (m.aerosols[a].saturates && first_water < 0) first_water = static_cast<int>(a);
  }
  for (std::size_t k = 0; k < scene.compositions.size(); ++k) {
    int into = first_water;
    for (std::size_t a = 0; a < m.aerosols.size(); ++a) {
      if (m.aerosols[a].saturates && m.aerosols[a].composition == static_cast<int>(k)) into = static_cast<int>(a);
    }
    m.condenses_into.push_back(into);
  }
  m.mixes = scene.compositions.size() > 1;
  m.entrains = entrains;
  for (const CompositionDef& c : scene.compositions) m.fades = m.fades || c.fade_in > 0 || c.fade_out > 0;
  m.fractions_change = m.fractions_change || m.mixes;
  return m;
}

float parcel_density_ratio(const Mixture::Start& s, float temperature, float ambient_temperature) {
  return 1.0f / ambient_over_parcel_density(s.molar_mass, temperature, s.loading, ambient_temperature);
}

float visibility(float age, float lifetime, float fade_in, float fade_out) {
  float v = 1.0f;
  if (fade_in > 0) v = std::min(v, age / fade_in);
  if (fade_out > 0) v = std::min(v, (lifetime - age) / fade_out);
  return std::clamp(v, 0.0f, 1.0f);
}

void update_mixture_state(WorldState& w, std::size_t lo, std::size_t hi) {
  const Mixture& m = w.mixture;
  Particles& P = w.particles;
  float* molar = P.f32(m.molar_mass).data();
  float* loading = P.f32(m.loading).data();
  std::vector<const float*> Y, A;
  for (const auto& s : m.species) Y.push_back(P.f32(s.attr).data());
  for (const auto& a : m.aerosols) A.push_back(P.f32(a.attr).data());
  const auto ns = m.species.size(), na = m.aerosols.size();
  // One particle (retire's turning into air) is not worth a thread team.
#pragma omp parallel for schedule(static) if (hi - lo >= 4096)
  for (std::size_t i = lo; i < hi; ++i) {
    float aerosol = 0, inv_m = 0, gas = 0;
    for (std::size_t a = 0; a < na; ++a) aerosol += std::max(A[a][i], 0.0f);
    for (std::size_t k = 0; k < ns; ++k) {
      const float f = std::max(Y[k][i], 0.0f);
      gas += f;
      inv_m += f / m.species[k].molar_mass;
    }
    // A particle of aerosol alone (gas fully evaporated away cannot happen;
    // gas = 0 only by round-off) keeps the molar mass of air.
    molar[i] = gas > 1e-12f && inv_m > 0 ? gas / inv_m : static_cast<float>(kMolarMassAir);
    loading[i] = gas > 1e-12f ? aerosol / gas : 0.0f;
  }
}

void update_settling(WorldState& w) {
  const Mixture& m = w.mixture;
  if (m.aerosols.empty()) return;
  Particles& P = w.particles;
  float* settling = P.f32(m.settling).data();
  const float* T = P.f32(P.core().temperature).data();
  std::vector<const float*> A;
  for (const auto& a : m.aerosols) A.push_back(P.f32(a.attr).data());
  const auto na = m.aerosols.size();
  const auto n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    float aerosol = 0, slip = 0;
    for (std::size_t a = 0; a < na; ++a) {
      const float f = std::max(A[a][i], 0.0f);
      aerosol += f;
      slip += f * m.aerosols[a].settling.at(T[i]);
    }
    settling[i] = aerosol > 0 ? slip / aerosol : 0.0f;
  }
}

}  // namespace wisp
