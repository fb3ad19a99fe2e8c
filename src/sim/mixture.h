#pragma once
// What the particles are made of, as a multi-component mixture (physics.md
// sections 2-3). Each particle carries the mass fraction of
// every gas species in the scene and of every composition's aerosol, as a
// fraction of the particle's mass, so the fractions sum to 1 and mixing that
// moves fractions between particles of fixed mass conserves every species.
// From them follow the particle's gas molar mass, its aerosol loading (kg
// aerosol per kg gas), the aerosol's mean settling speed, and so its
// buoyancy (wisp/gas.h, physics/buoyancy.h).

#include <string>
#include <vector>

#include "wisp/settling.h"
#include "wisp/particles.h"
#include "wisp/scene.h"

namespace wisp {

struct WorldState;

struct Mixture {
  struct Species {
    std::string name;
    float molar_mass;   // kg/mol
    AttrId attr;        // "Y_<name>"
  };
  struct Aerosol {
    int composition;
    AttrId attr;             // "aerosol_<composition>"
    SettlingTable settling;  // m/s along gravity, by the temperature of the gas around it (wisp/settling.h)
    float evaporation_rate;  // 1/s
    int evaporates_to;       // index into species
    bool saturates;          // water: evaporates and condenses toward saturation (wisp/gas.h)
  };
  // Per composition, what its particles start with and the rates they follow.
  struct Start {
    std::vector<float> fractions;  // species then aerosols, as in fraction()
    float molar_mass, loading;
    float settling_speed;          // m/s, at the composition's temperature
    float heat_capacity;           // J/(kg K), c_p of its gas: the species' values by mass fraction (wisp/gas.h)
    float cooling_rate, thermal_diffusivity, entrainment, fade_in, fade_out;
    // How far from ambient air it starts: the mass fraction that is not air,
    // and |1 - rho_a / rho_p| at the composition's temperature.
    float not_air, anomaly;
  };

  std::vector<Species> species;    // the union over the compositions, in order of appearance
  std::vector<Aerosol> aerosols;   // one per composition that carries aerosol
  std::vector<Start> start;        // per composition
  std::vector<float> conduction;   // per composition: solver.thermal_diffusivity + its own, m^2/s
  // Per composition: the water aerosol its supersaturated vapour condenses
  // into (its own if it has one, else the first), or -1 when none saturates.
  std::vector<int> condenses_into;
  int water = -1;                  // index of "H2O" in species, -1 when absent
  int air = -1;                    // index of "air" in species, -1 when absent
  AttrId mass, molar_mass, loading, settling, visibility;
  // Whether fractions can change: mixing between compositions, evaporation
  // or entrainment. When not, the derived values keep their starting values.
  bool fractions_change = false;
  bool mixes = false;              // more than one composition: the exchange pass runs
  bool entrains = false;           // some composition entrains ambient air (sim/entrain.cpp)
  bool fades = false;              // some composition fades in or out (visibility changes with age)

  std::size_t fraction_count() const { return species.size() + aerosols.size(); }
  AttrId fraction(std::size_t k) const {
    return k < species.size() ? species[k].attr : aerosols[k - species.size()].attr;
  }
};

// Registers the mixture's attributes on P and works out each composition's start.
Mixture make_mixture(const SceneDef& scene, Particles& P);

// kg/m^3 of a composition's gas at temperature T at emission, over the ambient air's.
float parcel_density_ratio(const Mixture::Start& s, float temperature, float ambient_temperature);

// The visible fraction at `age` of a particle that lives `lifetime` (fade in, fade out).
float visibility(float age, float lifetime, float fade_in, float fade_out);

// Molar mass and loading of particles [lo, hi) from their fractions.
void update_mixture_state(WorldState& w, std::size_t lo, std::size_t hi);

// Each particle's settling speed: the mean of its aerosols' speeds at its
// temperature, weighted by their mass fractions.
void update_settling(WorldState& w);

}  // namespace wisp
