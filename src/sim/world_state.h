#pragma once
// Everything a World owns. The stages (stages.h) are free functions over it.

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "colliders/collider.h"
#include "wisp/compiled_scene.h"
#include "wisp/error.h"
#include "core/kernel.h"
#include "core/rng.h"
#include "physics/boundary_density.h"
#include "physics/lattice_walls.h"
#include "sim/air_band.h"
#include "sim/fixed_sums.h"
#include "sim/grid.h"
#include "sim/mixture.h"
#include "sim/open_faces.h"
#include "sim/partition.h"
#include "wisp/particles.h"
#include "wisp/profile.h"
#include "wisp/scene.h"

namespace wisp {

struct EmitterState {
  Pcg32 rng{1, 0};
  double carry = 0;      // fractional particles owed by a continuous emitter
  bool fired = false;    // a burst fires once
  float mass = 0;        // kg per particle it emits (its gas's density at its temperature)
  bool warned_inside = false;  // has said that it places particles inside a collider (not checkpointed)
};

// Aerosol a collider took, binned on its surface (rest frame) by cells one
// particle spacing wide: the deposition map. Bins are kept in key order so
// the map is written the same way on every run.
struct DepositBin {
  double mass = 0;              // kg
  double x = 0, y = 0, z = 0;   // kg m: mass-weighted sum of where it landed
};
struct ColliderLedger {
  double deposited = 0;  // kg, stuck to the surface
  double filtered = 0;   // kg, left in the collider by particles passing through it
  std::map<int64_t, DepositBin> bins;
};

// Where the aerosol went, kg, since the start (airborne = what the particles
// still carry; what evaporated is the rest).
struct AerosolLedger {
  double emitted = 0;
  double retired = 0;    // carried out by particles removed at their lifetime or an open boundary
};

// Collision culling: per grid cell, which colliders' bands touch it (bit c
// for collider c, the last bit for collider 62 and any after it, bit 63 for
// the walls of a closed domain), and the cells where any does.
struct ColliderCells {
  std::vector<uint64_t> mask;
  std::vector<uint32_t> marked;  // ascending
  uint64_t tests = 0;            // distance queries made, since the start
  uint64_t unculled = 0;         // those testing every particle against every collider would have made
};
constexpr int kWallBit = 63;
constexpr int kLastColliderBit = 62;

// Per-cell means for the cell_average neighbour mode.
struct CellAverages {
  std::vector<float> count, x, y, z, vx, vy, vz, temperature, number_density, pressure, omega_mag, mass, alpha;
};

// One thread's neighbour lists for the dfsph solves: particles lo..hi-1 in
// order, each list padded to whole lanes, `padded` holding each one's length.
// Positions do not change between the step's two solves, so the lists the
// first pass gathers serve every later pass of both (sim/solve_lists.h).
struct SolveLists {
  std::vector<uint32_t> list;   // each particle's neighbours, padded to whole lanes (pair_terms.h)
  std::vector<uint32_t> count;  // each particle's neighbours before the padding
  uint32_t lo = 0, hi = 0;
  uint64_t epoch = 0;  // DfsphScratch::epoch they were gathered in; 0: never
};

// sim/coarse_level.h's aggregates and their operator, for one step.
struct CoarseScratch {
  static constexpr int kSlots = 8;  // aggregates a particle's neighbours can touch (two a side)
  float origin[3] = {0, 0, 0};
  float inv_width[3] = {1, 1, 1};        // aggregates per metre along each axis
  int dims[3] = {1, 1, 1};
  std::vector<int32_t> of;                // each particle's aggregate, -1 in a buffer
  std::vector<int32_t> slot_of;           // kSlots per particle: the aggregates of c_{j,a}, -1 unused
  std::vector<float> slot_c;              // 3 kSlots per particle: c_{j,a}
  std::vector<double> a;                  // 27 per aggregate: A_c(I, I + offset), offsets (dx, dy, dz) in -1..1
  std::vector<double> b, x, r, p, q, z;   // the coarse solve's vectors
  FixedSums sums;                         // A_c's, then b's
  std::vector<FixedSums> thread_sums;     // each thread's part of A_c's
};

// Per-particle state of the dfsph solves, sized only when the scene uses them.
struct DfsphScratch {
  std::vector<float> inv_d, beta, error;  // 1 / (the solve's diagonal), the pressure factor, each particle's error
  std::vector<float> kept_v;              // the velocities (vx, then vy, then vz) before a warm start
  std::vector<float> pos4, vel4;          // (x, y, z, beta) and (vx, vy, vz, 0) a particle (sim/packed_lanes.h)
  uint64_t warm_starts_undone = 0;        // warm starts that raised the error, and were taken back
  std::vector<SolveLists> lists;          // one per thread
  uint64_t epoch = 0;                     // counts the passes that gathered lists anew: lists of an older one are stale
  // Both on unless the environment says otherwise (WISP_DFSPH_WARM_START=off,
  // WISP_DFSPH_LISTS=search), for comparisons: the results are the same
  // either way for the lists, and close for the warm start.
  bool warm_start = true;
  bool reuse_lists = true;
  // Each correction applies this share of the beta its particle asks for. A
  // smoke with a free surface converges unrelaxed; air fills the domain, and
  // a fluid confined on every side makes the unrelaxed (Jacobi) iteration
  // overshoot and grow (a still air box blew up in its second step). Half,
  // as IISPH relaxes its Jacobi iteration (Ihmsen et al. 2014). Smoke stays
  // unrelaxed: relaxed, its solves blew up where it meets a wall or a plate
  // (tests/scenes/spread_mixed.json with dfsph, 0.26 s in), walls whose share
  // of the density the smoke-only solves see but cannot push against
  // (wall_terms); unrelaxed, a closed box filled with smoke stirs itself up
  // at smoothing ratio 1.5 (docs/performance.md).
  float relaxation = 1.0f;
  // Air mode's coarse level (sim/coarse_level.h, sim/pressure_solve.cpp): on
  // with an open face unless WISP_DFSPH_COARSE=off, with what it needs.
  bool coarse_level = false;
  std::vector<float> rate, predicted;  // D delta / Dt, and the error it predicts
  CoarseScratch coarse;
  // Whether the walls' density (sim/boundary.cpp) takes part in the solves:
  // in air mode, where the fluid fills the domain and must rest against its
  // walls. Smoke alone keeps off them by the collision stage, as it always has.
  bool wall_terms = false;
  std::vector<float> delta;  // with cell averages: the number density the solves correct (sim/solve_density.h)
  void resize(std::size_t n) {
    for (auto* v : {&inv_d, &beta, &error}) v->resize(n);
    if (coarse_level) rate.resize(n);
  }
};

// What the dfsph solves did since World::take_solver_stats last asked.
struct SolverTally {
  uint64_t steps = 0;
  uint64_t divergence_iterations = 0, density_iterations = 0;
  double density_error = 0;  // summed over the steps: the mean error each density solve left
};

// Aerosol one particle left on one collider in a step (kg): stuck to it, and
// left in it passing through. A particle records up to kTakeSlots colliders a
// step (two walls of a corner); a third shares the last record.
struct Take {
  uint8_t collider = 0;  // index + 1, or 0 for none
  float deposit = 0, filtered = 0;
};
constexpr int kTakeSlots = 2;

// Per-particle quantities recomputed every step, kept between steps only to
// reuse their memory.
struct StepScratch {
  std::vector<float> ax, ay, az, dtemp;      // accelerations, dT/dt
  std::vector<float> wx, wy, wz, wmag;       // vorticity and its magnitude
  // Read by every pair (number-density SPH, Solenthaler & Pajarola 2008):
  // 1/delta (the particle's volume), p/delta^2, the conduction diffusivity.
  std::vector<float> inv_delta, p_d2, alpha;
  // What walls add: number density, and n0 A(d) n (physics/boundary_density.h;
  // the domain's walls in air mode: physics/lattice_walls.h).
  std::vector<float> bdelta, bgx, bgy, bgz;
  // With a moving collider only (else empty): the rate at which its motion
  // raises each particle's wall density, v_wall . bg summed over the walls
  // (the solves' source must see a wall coming as much as a particle).
  std::vector<float> bgv;
  // Aerosol each particle left on colliders this step, kTakeSlots per particle.
  std::vector<Take> takes;
  std::vector<std::vector<float>> dfraction;  // d(mass fraction)/dt, per fraction, when they change
  std::vector<uint8_t> keep;
  std::vector<int8_t> buffer_face;  // air mode with open faces: the face whose buffer each particle is in, or -1
  std::vector<std::vector<uint32_t>> neighbours;  // one query buffer per thread
  DfsphScratch dfsph;
  static constexpr std::size_t bytes_per_particle = 15 * sizeof(float) + sizeof(uint8_t) + kTakeSlots * sizeof(Take);
  void resize(std::size_t n, int threads) {
    for (auto* v : {&ax, &ay, &az, &dtemp, &wx, &wy, &wz, &wmag, &inv_delta, &p_d2, &alpha, &bdelta, &bgx, &bgy,
                    &bgz}) {
      v->resize(n);
    }
    takes.resize(kTakeSlots * n);
    for (auto& v : dfraction) v.resize(n);
    keep.resize(n);
    if (neighbours.size() < static_cast<std::size_t>(threads)) neighbours.resize(static_cast<std::size_t>(threads));
  }
};

struct WorldState {
  std::shared_ptr<const CompiledScene> compiled;  // what the world was built from (the colliders' solids)
  SceneDef scene;                                 // compiled->def()
  CubicSpline kernel;
  float rest_number_density = 0;  // 1/m^3, 1 / spacing^3 (air mode: the lattice's, sim/world.cpp); a particle's rest density is its mass times this
  Particles particles;
  Mixture mixture;
  Grid grid;
  GridScratch grid_scratch;
  CellAverages cells;
  StepScratch scratch;
  std::vector<EmitterState> emitters;
  std::vector<Vec3> emit_points;  // reused by the emit stage
  std::vector<Collider> colliders;
  std::vector<ColliderLedger> ledgers;  // one per collider
  AerosolLedger aerosol;
  ColliderCells collider_cells;
  BoundaryKernel boundary;
  LatticeWalls lattice_walls;
  AirBand band;  // air mode with ambient.air_band (sim/air_band.h)  // air mode: the domain's walls (physics/lattice_walls.h)
  AttrId passage = 0;    // u8: index + 1 of the porous collider a particle is passing through, or 0
  // f32: what each step's displacement lost to the rounding of the float
  // position, carried into the next step, so that a particle's position is
  // x + carry to far below a float's spacing (sim/integrate.cpp).
  AttrId carry_x = 0, carry_y = 0, carry_z = 0;
  // f32, dfsph scenes only: the stiffness each solve applied to the particle
  // last step, summed over its corrections, with the time step taken out
  // (beta dt for the divergence solve, beta dt^2 for the density solve): the
  // next step's warm start (sim/pressure_solve.cpp).
  AttrId kappa_divergence = 0, kappa_density = 0;
  int air = -1;          // air mode: the composition the domain is filled with (sim/air.h), else -1
  OpenFaces open;        // air mode: the buffer layers of the open faces (sim/open_faces.h)

  // kg of gas that one kg of particle mass stands for: the ambient air's
  // density (p M / R T) over solver.rest_density, 1 at the default rest density.
  float physical_mass = 1;

  double time = 0;
  uint64_t steps = 0;
  double last_dt = 0;
  uint32_t next_id = 0;
  float max_accel = 0;   // m/s^2, from the last forces pass (for the time step)
  uint64_t neighbour_sum = 0;  // over particles, from the last density pass
  uint32_t neighbour_max = 0;
  std::size_t neighbour_particles = 0;
  bool particle_limit_reached = false;  // warned once, when emission or splitting first hit the limit
  std::vector<std::string> warnings;    // not yet taken by World::take_warnings
  uint64_t dfsph_divergence_iterations = 0;  // corrections made, over all steps
  uint64_t dfsph_density_iterations = 0;
  SolverTally tally;  // since the last World::take_solver_stats
  Profile profile;

  // Spread over processes (sim/partition.h), or null: the whole simulation.
  std::unique_ptr<Partition> part;
  bool replicated_all = false;  // every particle here is on every process (at the start, after a load)
  std::size_t children_from = 0;    // the particles split_grown added (after those of the last step)
  std::size_t replicated_from = 0;  // the particles the emit stage added, the same on every process
  // World(scene, part) building its share of the initial state: each process
  // a run of the air, the last the bursts at t = 0 (sim/air.cpp, sim/emit.cpp).
  bool building_share = false;
  // Each particle's place in the order one process would hold them in before
  // the sort (set by exchange): what orders a cell's particles.
  std::vector<uint32_t> sequence;
  std::size_t alive_elsewhere = 0;  // particles other processes own
  GridFrame frame;                  // the grid frame of the whole simulation (set by exchange)
  // The particles this process owns after the grid stage, [own_begin,
  // own_end) of the sorted ones (all of them in a single process), and the
  // keys of their cells, [own_key_lo, own_key_hi).
  uint32_t own_begin = 0, own_end = 0;
  uint64_t own_key_lo = 0, own_key_hi = UINT64_MAX;
  std::vector<DepositEvent> deposit_events;  // kept for the first process until the frame is written
  std::vector<RetireEvent> retire_events;
};

// Whether this process owns cell (i, j, k) of its grid.
inline bool owns_cell(const WorldState& w, int32_t i, int32_t j, int32_t k) {
  const Grid& g = w.grid;
  const uint64_t key = frame_key(i + g.base[0], j + g.base[1], k + g.base[2]);
  return key >= w.own_key_lo && key < w.own_key_hi;
}
inline bool owns_cell(const WorldState& w, std::size_t linear) {
  const Grid& g = w.grid;
  const auto d0 = static_cast<std::size_t>(g.dims[0]), d1 = static_cast<std::size_t>(g.dims[1]);
  return owns_cell(w, static_cast<int32_t>(linear % d0), static_cast<int32_t>(linear / d0 % d1),
                   static_cast<int32_t>(linear / (d0 * d1)));
}

}  // namespace wisp
