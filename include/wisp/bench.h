#pragma once
// The block benchmark: a closed box filled with a lattice at rest, no gravity,
// the full pair-force set on (pressure, viscosity, heat, vorticity and its
// confinement). Shared by `wisp bench` and bench/.

#include <array>
#include <cstddef>
#include <cstdint>

#include "wisp/profile.h"
#include "wisp/scene.h"

namespace wisp {

// A cube-ish lattice of about `particles` particles at 1 cm spacing.
SceneDef block_scene(std::size_t particles, float smoothing_ratio, NeighbourMode mode);

struct BenchConfig {
  std::size_t particles = 100000;
  int steps = 10;          // timed steps per repeat
  int repeats = 5;         // the figures are medians over repeats
  int threads = 1;
  float smoothing_ratio = 1.5f;
  NeighbourMode mode = NeighbourMode::exact;
};

struct BenchResult {
  std::size_t particles = 0;
  double mean_neighbours = 0;   // i included
  uint32_t max_neighbours = 0;
  double step_ms = 0;           // median over repeats of the mean step time
  std::array<double, static_cast<int>(Stage::count)> stage_ms{};  // per step, from the median repeat
  double particle_steps_per_second = 0;
  double world_bytes_per_particle = 0;  // arrays the world holds
  double rss_bytes_per_particle = 0;    // process peak resident memory / particles
};

BenchResult run_block_bench(const BenchConfig& config);

// Peak resident memory of this process so far (bytes), from /proc.
std::size_t peak_rss_bytes();

}  // namespace wisp
