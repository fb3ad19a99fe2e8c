#pragma once
// The simulation: particles, grid, emitters and colliders of one scene, and
// the time step that advances them.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "wisp/compiled_scene.h"
#include "wisp/error.h"
#include "wisp/particles.h"
#include "wisp/profile.h"
#include "wisp/scene.h"

namespace wisp {

struct WorldState;
class Partition;

// What one collider has taken, since the start.
struct ColliderTake {
  double deposited = 0;  // kg of aerosol stuck to its surface
  double filtered = 0;   // kg of aerosol left in it by particles passing through
};

// One bin of a collider's deposition map: a cell one particle spacing wide of
// its surface (in its rest frame, so the map moves with it).
struct DepositPoint {
  Vec3 position;  // m, world, the mass-weighted mean of where the aerosol landed, as the collider is now
  double mass;    // kg
};

// Where the emitted aerosol is (kg). airborne + deposited + filtered + retired
// = emitted, less what evaporated into gas.
struct AerosolBalance {
  double emitted = 0, airborne = 0, deposited = 0, filtered = 0, retired = 0;
};

// Collision culling (sim/collider_cells.h): distance queries made since the
// start, and how many testing every particle against every collider would
// have made.
struct CullingCount {
  uint64_t tests = 0, unculled = 0;
};

// What the dfsph solves did over some steps (all zero for WCSPH).
struct SolverStats {
  uint64_t steps = 0;                  // steps the solves ran in
  uint64_t divergence_iterations = 0;  // corrections, summed over those steps
  uint64_t density_iterations = 0;
  double density_error = 0;            // the mean compression each density solve left (fraction), summed over the steps
};

class World {
 public:
  // Fires the bursts that start at t = 0 and computes density and pressure, so
  // that the state before the first step is complete (it is frame 0). The
  // colliders come built (compile_scene), so nothing here can fail.
  explicit World(std::shared_ptr<const CompiledScene> scene);
  // The same world spread over processes from the start (every process of
  // the partition constructs it at once): each builds only its share of the
  // initial air, the last keeps the bursts at t = 0, and the first grid and
  // densities are made with the ghosts, so that the processes' particles in
  // order are those World(scene) holds, bit for bit.
  World(std::shared_ptr<const CompiledScene> scene, std::unique_ptr<Partition> part);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  // One time step of length dt (s): emit, grid, density, forces, integrate,
  // collide, retire. Fails only when the simulation diverged.
  Status step(double dt);
  // Steps until time() == t_end exactly, each step within the time-step limit.
  // With should_stop, asks it after each step and returns early (time() <
  // t_end) when it says so; continuing later gives the same steps.
  Status advance_to(double t_end, const std::function<bool()>& should_stop = {});
  // The largest stable time step for the current state (s).
  double stable_dt() const;

  const SceneDef& scene() const;
  // What the world was built from, to share with the pictures of it.
  const std::shared_ptr<const CompiledScene>& compiled() const;
  // The particles, sorted by grid cell: their order changes every step, so
  // follow a particle by its "id" attribute, not its index.
  const Particles& particles() const;

  // The particles' values to change by hand between steps (a velocity or
  // temperature field set up in code, scripts, tests); the count and the
  // attribute set stay as they are. Call update() after a change.
  Particles& edit_particles();
  // Sorts into the grid and recomputes density, pressure and vorticity for
  // the particles as they are now (after edit_particles()).
  void update();
  // Vorticity omega = curl v of particle i (1/s), from the last density pass.
  Vec3 vorticity(std::size_t i) const;

  double time() const;
  uint64_t step_count() const;
  double last_dt() const;
  const Profile& profile() const;
  void reset_profile();
  // The number density (1/m^3) at which the solver holds a particle at rest:
  // its rest density is its mass times this. In air mode the air lattice's
  // own (above 1 / spacing^3 by the kernel's lattice-sum error).
  double rest_number_density() const;
  // Mean and largest neighbour count (i included) of the last density pass
  // (in cell_average mode, the cell means within the support).
  double mean_neighbours() const;
  uint32_t max_neighbours() const;
  // Corrections the dfsph solves made, both solves, over all steps so far.
  uint64_t pressure_iterations() const;
  // What the dfsph solves did since the last call (or the start); then starts
  // counting again. Kept in checkpoints, so a resumed run counts on.
  SolverStats take_solver_stats();
  // Bytes held by the world: particle attributes, grid and step scratch.
  std::size_t memory_bytes() const;
  // What the world has warned of since the last call (reaching
  // solver.max_particles), oldest first; the list is then empty.
  std::vector<std::string> take_warnings();

  // Colliders at the current time: signed distance from p to collider c's
  // fluid region (negative where no particle may be), and what each has taken.
  float collider_distance(std::size_t c, Vec3 p) const;
  std::vector<ColliderTake> collider_takes() const;
  // Collider c's deposition map, bins in a fixed order.
  std::vector<DepositPoint> deposits(std::size_t c) const;
  AerosolBalance aerosol_balance() const;
  // The same less the airborne part (0), which reads the particles: a spread
  // run sums it over its processes (io/frame_sums.h).
  AerosolBalance aerosol_ledger() const;
  // Points on collider c's surface as it is now, within the domain: a grid
  // of about `resolution` nodes along the longest side, each near-surface
  // node moved onto the surface (for pictures).
  std::vector<Vec3> collider_surface(std::size_t c, int resolution) const;
  // Every collider's, in the scene's order.
  std::vector<std::vector<Vec3>> collider_surfaces(int resolution) const;
  CullingCount culling() const;

  // The complete state a later run continues from exactly: every particle
  // attribute in its order, the emitters' random streams and counters, the
  // time, the step count and what the next time step depends on. Raw bytes;
  // io.h frames them as a checkpoint file.
  std::string save_state() const;
  // Its bytes in the pieces that lie round the particle columns, for a
  // state written by several processes at once (src/mpi/): the head, with
  // `particles` as the particle count; before each attribute's column its
  // name and type; the tail after the last column. save_state() is head,
  // then each column's piece followed by that column's values, then tail.
  struct StatePieces {
    std::string head;
    std::vector<std::string> before_column;
    std::string tail;
  };
  StatePieces state_pieces(uint64_t particles) const;
  // Replaces this world's state with one save_state() made for the same
  // scene; fails (invalid_input) when the bytes do not fit the scene.
  Status load_state(std::string_view bytes);
  // Spread over processes: the state with particles [first, last) alone, and
  // loading one as this process's share (the processes' shares in process
  // order are the whole state's particles), so that a resumed run is never
  // whole on every process.
  std::string save_state_rows(std::size_t first, std::size_t last) const;
  Status load_share(std::string_view bytes);

  // Spreads this world over processes (sim/partition.h; src/mpi/): every
  // process builds the same world, then sets its part here, before the
  // first step. Null: the whole simulation (the default).
  void set_partition(std::unique_ptr<Partition> part);
  Partition* partition();
  // Spread over processes: before a frame's outputs the first process takes
  // the ledgers and counts of the whole simulation (every process calls it)
  // and, with `particles`, a copy of every particle in the order one process
  // keeps them (runs write their files without it; the tests compare it with
  // one process's world); afterwards it lets them go. True where this process then holds every particle (before
  // the first step every process does). Without a partition it does
  // nothing, and holds every particle.
  bool collect_parts(bool particles = true);
  void release_parts();

 private:
  std::unique_ptr<WorldState> s_;
};

}  // namespace wisp
