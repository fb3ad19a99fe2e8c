#pragma once
// The benchmark suite behind `wisp bench` and bench/:
//   block    a closed box filled with a lattice at rest, no gravity, every pair
//            term on (pressure, viscosity, heat, vorticity and confinement);
//   scaling  the block from 10 000 to 2 000 000 particles;
//   air      the block beside the same box filled with air at rest (air
//            mode, its dfsph solves), timed in turn;
//   plume    a scene run as a user runs it, with its adaptive time step;
//   search   the neighbour search alone (grid build, sort, and one query per
//            particle), on uniform and clustered particles.
// Every figure is a median over repeats.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "wisp/compiled_scene.h"
#include "wisp/particles.h"
#include "wisp/profile.h"
#include "wisp/scene.h"

namespace wisp {

// A cube-ish lattice of about `particles` particles at 1 cm spacing.
SceneDef block_scene(std::size_t particles, float smoothing_ratio, NeighbourMode mode);

// The same box in air mode: filled with the ambient air instead of a burst of
// smoke, read through the loader so that air mode's rules apply to it as to a
// user's scene (dfsph, and its closed-box density bound).
SceneDef air_block_scene(std::size_t particles, float smoothing_ratio, NeighbourMode mode);

struct BenchConfig {
  std::size_t particles = 100000;
  int steps = 10;          // timed steps per repeat
  int repeats = 5;         // the figures are medians over repeats
  int threads = 1;
  float smoothing_ratio = 1.5f;
  NeighbourMode mode = NeighbourMode::exact;
  PressureSolver solver = PressureSolver::wcsph;  // dfsph: the block's case is named "block (dfsph)"
  bool air = false;  // air_block_scene, named "block (air)"; its solver is air mode's
};

// One line of results. Fields a benchmark does not measure stay 0.
struct BenchResult {
  std::string suite, name;      // e.g. "scaling", "block 1000k"
  std::string mode = "exact";   // neighbour mode
  float smoothing_ratio = 0;
  int threads = 1;
  int repeats = 0;
  std::size_t particles = 0;    // mean over the timed steps for a plume
  double mean_neighbours = 0;   // i included
  uint32_t max_neighbours = 0;
  double step_ms = 0;           // median over repeats of the mean step time
  std::array<double, static_cast<int>(Stage::count)> stage_ms{};  // per step, from the median repeat
  double particle_steps_per_second = 0;
  double steps_per_second = 0;
  double wall_per_sim_second = 0;   // plume: wall seconds per simulated second
  double search_ms = 0, search_grid_ms = 0, search_query_ms = 0;  // search suite
  double world_bytes_per_particle = 0;  // arrays the world holds
  double rss_bytes_per_particle = 0;    // process peak resident memory / particles
  // mpi suite: processes, and what each sent per step (the most of any, its
  // particle exchange: migration and ghosts) and the ghosts it held.
  int ranks = 1;
  double sent_bytes_per_step = 0, sent_messages_per_step = 0, ghosts_per_rank = 0;
  // Why a block case stopped (a step failed: the simulation diverged), as
  // World::step said it; empty when every step ran. Its figures are then not
  // to be read.
  std::string failed;
};

BenchResult run_block_bench(const BenchConfig& config);

// `repeats` whole runs of a scene (to its last frame) at `threads`: what a
// user waits for.
BenchResult run_plume_bench(const std::shared_ptr<const CompiledScene>& scene, int threads, int repeats);

// A scene run untimed to warmup_seconds, then, for each thread count,
// `repeats` runs of `steps` steps going on from there: the figures of a
// plume at the size it has then.
std::vector<BenchResult> run_steady_plume_bench(const std::shared_ptr<const CompiledScene>& scene,
                                                const std::vector<int>& threads, int repeats, double warmup_seconds,
                                                int steps);

// Grid build and sort plus one neighbour query per particle, with the
// support of the block at ratio 1.0 (2 x spacing). Before each repeat the
// particles are moved by up to a quarter of their spacing, so the sort has
// work to do. Clustered: half the particles in four dense blobs.
BenchResult run_search_bench(std::size_t particles, bool clustered, int threads, int repeats);

// What the figures were measured with: "native" (-march=native) or
// "x86-64", and the neighbour query's vector path ("avx512", "avx2", "scalar").
std::string build_kind();
std::string query_path();

// Peak resident memory of this process so far (bytes), from /proc, and a
// reset of that peak so the next benchmark measures its own.
std::size_t peak_rss_bytes();
void reset_peak_rss();

// The grid stage alone (sort by cell, then each cell's range) over a copy of
// `particles`, for bench/'s BM_GridBuild. Each build() after the first
// re-sorts particles that are already sorted, as a step's grid stage does.
class GridBuildTimer {
 public:
  GridBuildTimer(const Particles& particles, float support);
  ~GridBuildTimer();
  GridBuildTimer(const GridBuildTimer&) = delete;
  GridBuildTimer& operator=(const GridBuildTimer&) = delete;
  void build();
  std::size_t particles() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace wisp
