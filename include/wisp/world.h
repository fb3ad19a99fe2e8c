#pragma once
// The simulation: particles, grid, emitters and colliders of one scene, and
// the time step that advances them.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "wisp/error.h"
#include "wisp/particles.h"
#include "wisp/profile.h"
#include "wisp/scene.h"

namespace wisp {

struct WorldState;

class World {
 public:
  // Fires the bursts that start at t = 0 and computes density and pressure, so
  // that the state before the first step is complete (it is frame 0).
  explicit World(const SceneDef& scene);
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
  // The particles, sorted by grid cell: their order changes every step, so
  // follow a particle by its "id" attribute, not its index.
  const Particles& particles() const;

  double time() const;
  uint64_t step_count() const;
  double last_dt() const;
  const Profile& profile() const;
  void reset_profile();
  // Mean and largest neighbour count (i included) of the last density pass
  // (in cell_average mode, the cell means within the support).
  double mean_neighbours() const;
  uint32_t max_neighbours() const;
  // Corrections the dfsph solves made, both solves, over all steps so far.
  uint64_t pressure_iterations() const;
  // Bytes held by the world: particle attributes, grid and step scratch.
  std::size_t memory_bytes() const;
  // What the world has warned of since the last call (reaching
  // solver.max_particles), oldest first; the list is then empty.
  std::vector<std::string> take_warnings();

  // The complete state a later run continues from exactly: every particle
  // attribute in its order, the emitters' random streams and counters, the
  // time, the step count and what the next time step depends on. Raw bytes;
  // io.h frames them as a checkpoint file.
  std::string save_state() const;
  // Replaces this world's state with one save_state() made for the same
  // scene; fails (invalid_input) when the bytes do not fit the scene.
  Status load_state(std::string_view bytes);

 private:
  // Sorts into the grid and computes density and pressure for the current state.
  void refresh();

  std::unique_ptr<WorldState> s_;
};

}  // namespace wisp
