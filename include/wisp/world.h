#pragma once
// The simulation: particles, grid, emitters and colliders of one scene, and
// the time step that advances them.

#include <cstdint>
#include <memory>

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
  Status advance_to(double t_end);
  // The largest stable time step for the current state (s).
  double stable_dt() const;

  const SceneDef& scene() const;
  const Particles& particles() const;
  // Mutable access for tests and tools that set up states by hand; call
  // refresh() afterwards so density and pressure match the new positions.
  Particles& particles_mut();
  void refresh();

  double time() const;
  uint64_t step_count() const;
  double last_dt() const;
  const Profile& profile() const;
  void reset_profile();
  // Mean and largest neighbour count (i included) in the last density pass.
  double mean_neighbours() const;
  uint32_t max_neighbours() const;
  // Bytes held by the world: particle attributes, grid and step scratch.
  std::size_t memory_bytes() const;

 private:
  std::unique_ptr<WorldState> s_;
};

}  // namespace wisp
