#pragma once
// The stages of a time step, in the order World::step() calls them.

#include <cstdint>
#include <initializer_list>

#include "wisp/error.h"

namespace wisp {

struct WorldState;

// How many more particles fit under solver.max_particles, of `wanted`; the
// first time fewer fit, a warning is kept for World::take_warnings.
std::size_t room_for(WorldState& w, std::size_t wanted, const char* what);
// Creates the particles that emitters owe for [time, time + dt).
void emit(WorldState& w, double dt);
// Fires the bursts due at t = 0, before the first step.
void emit_initial(WorldState& w);
// Sorts particles by cell and rebuilds the grid.
void build_grid(WorldState& w);
// A part of a simulation spread over processes (sim/partition.h): after the
// last neighbour pass, the ghosts are dropped, with their step scratch.
void drop_ghosts(WorldState& w);
// Spread: the ghosts take their owners' values of per-particle arrays
// (Partition::refresh_ghosts); in a single process, nothing.
void refresh_ghosts(WorldState& w, std::initializer_list<float*> values);
// Marks the cells near colliders and closed walls (sim/collider_cells.h;
// part of the grid stage).
void mark_collider_cells(WorldState& w);
// What walls add to the density of the particles near them, and its gradient
// (sim/boundary.cpp; part of the density stage).
void boundary_density(WorldState& w);
// Density, pressure and vorticity from the neighbours.
void compute_density(WorldState& w);
// The walls' pressure push (part of the forces stage).
void boundary_forces(WorldState& w);
// Keeps the density pass's neighbour count (sum and largest) for statistics.
void record_neighbours(WorldState& w, uint64_t sum, uint32_t max);
// Accelerations and dT/dt: pair terms from the neighbours, then body forces.
void compute_forces(WorldState& w);
// d(mass fraction)/dt of every particle: exchange with the neighbours
// (mixing), evaporation and entrainment (part of compute_forces).
void composition_rates(WorldState& w);
// Mass fractions += their rates dt, then molar mass and loading from them
// (part of the integrate stage).
void integrate_composition(WorldState& w, double dt);
// Ambient air taken in at the smoke's edge (sim/entrain.cpp; part of the
// integrate stage), and particles that took in their own volume split in two
// (part of the emit stage).
void entrain(WorldState& w, double dt);
void split_grown(WorldState& w);
// Symplectic Euler in two halves: v += a dt, then x += v dt (and T, age).
// The second fails when a value is non-finite or a speed runs away.
void integrate_velocity(WorldState& w, double dt);
Status integrate_position(WorldState& w, double dt);
// pressure_solver "dfsph": removes the velocity field's compression rate
// (after the density pass), and the compression the step would make (after
// integrate_velocity). Both change velocities only.
void solve_divergence(WorldState& w, double dt);
void solve_density(WorldState& w, double dt);
// Moves the colliders to the end of the step, keeps particles out of them and
// the closed domain walls, and applies their materials (sim/collide.cpp).
void collide(WorldState& w, double dt);
// Removes particles past their lifetime or outside an open domain.
void retire(WorldState& w);
// The largest stable time step for the current state.
double stable_dt(const WorldState& w);

}  // namespace wisp
