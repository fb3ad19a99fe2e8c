#pragma once
// Aerosol bookkeeping: what emitters made, what left with retired particles,
// what each collider took (sim/world_state.h, AerosolLedger and
// ColliderLedger), so that airborne + deposited + filtered + retired =
// emitted (less what evaporated) can be checked and reported.

#include <vector>

#include "sim/world_state.h"

namespace wisp {

// Raw columns of the mixture, for changing a particle's aerosol in place.
struct AerosolColumns {
  float* mass;
  std::vector<float*> aerosol;  // mass fractions, one per aerosol
  std::vector<float*> species;  // mass fractions, one per gas species
};
AerosolColumns aerosol_columns(WorldState& w);

// kg of aerosol particle i carries.
float aerosol_mass(const WorldState& w, std::size_t i);
// Adds kg of aerosol that left the air with a retired particle (or one that
// turned into air: `removed` false) to the ledger; spread over processes,
// keeps it as an event for the first process to add in one process's order.
void count_retired(WorldState& w, float aerosol, bool removed);
// kg of aerosol all particles carry, summed in order.
double airborne_aerosol(const WorldState& w);
// Adds what the collide pass took this step to the colliders' ledgers and
// deposition maps, in cell order (the same on any number of threads), and
// brings the particles' derived mixture values up to date.
// Spread over processes, it keeps them as events instead (sim/partition.h),
// which the first process adds with add_deposit.
void record_deposits(WorldState& w);
void add_deposit(ColliderLedger& ledger, float deposit, float filtered, Vec3 rest, float spacing);

}  // namespace wisp
