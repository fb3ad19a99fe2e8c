#pragma once
// Everything a World owns. The stages (stages.h) are free functions over it.

#include <cstdint>
#include <vector>

#include "colliders/collider.h"
#include "core/kernel.h"
#include "core/rng.h"
#include "sim/grid.h"
#include "sim/mixture.h"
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

// Per-cell means for the cell_average neighbour mode.
struct CellAverages {
  std::vector<float> count, x, y, z, vx, vy, vz, temperature, number_density, pressure, omega_mag, mass, alpha;
};

// Per-particle state of the dfsph solves, sized only when the scene uses them.
struct DfsphScratch {
  std::vector<float> inv_d, beta, error;  // 1 / (the solve's diagonal), the pressure factor, each particle's error
  void resize(std::size_t n) {
    for (auto* v : {&inv_d, &beta, &error}) v->resize(n);
  }
};

// Per-particle quantities recomputed every step, kept between steps only to
// reuse their memory.
struct StepScratch {
  std::vector<float> ax, ay, az, dtemp;      // accelerations, dT/dt
  std::vector<float> wx, wy, wz, wmag;       // vorticity and its magnitude
  // Read by every pair (number-density SPH, Solenthaler & Pajarola 2008):
  // 1/delta (the particle's volume), p/delta^2, the conduction diffusivity.
  std::vector<float> inv_delta, p_d2, alpha;
  std::vector<std::vector<float>> dfraction;  // d(mass fraction)/dt, per fraction, when they change
  std::vector<uint8_t> keep;
  std::vector<std::vector<uint32_t>> neighbours;  // one query buffer per thread
  DfsphScratch dfsph;
  static constexpr std::size_t bytes_per_particle = 11 * sizeof(float) + sizeof(uint8_t);
  void resize(std::size_t n, int threads) {
    for (auto* v : {&ax, &ay, &az, &dtemp, &wx, &wy, &wz, &wmag, &inv_delta, &p_d2, &alpha}) v->resize(n);
    for (auto& v : dfraction) v.resize(n);
    keep.resize(n);
    if (neighbours.size() < static_cast<std::size_t>(threads)) neighbours.resize(static_cast<std::size_t>(threads));
  }
};

struct WorldState {
  SceneDef scene;
  CubicSpline kernel;
  float rest_number_density = 0;  // 1/m^3, 1 / spacing^3: a particle's rest density is its mass times this
  Particles particles;
  Mixture mixture;
  Grid grid;
  GridScratch grid_scratch;
  CellAverages cells;
  StepScratch scratch;
  std::vector<EmitterState> emitters;
  std::vector<Vec3> emit_points;  // reused by the emit stage
  std::vector<Collider> colliders;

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
  Profile profile;
};

}  // namespace wisp
