// The block benchmark spread over the processes mpirun started
// (wisp bench --suite mpi): the same block as run_block_bench, each step
// timed from a barrier to a barrier, so that it is the slowest process's.
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "mpi/mpi_partition.h"
#include "run/bench_support.h"
#include "wisp/bench.h"
#include "wisp/run.h"
#include "wisp/scene_load.h"
#include "wisp/spread.h"
#include "wisp/world.h"

namespace wisp {

BenchResult run_spread_block_bench(const BenchConfig& cfg) {
  set_threads(cfg.threads);
  const SceneDef scene = cfg.air ? air_block_scene(cfg.particles, cfg.smoothing_ratio, cfg.mode)
                                 : block_scene(cfg.particles, cfg.smoothing_ratio, cfg.mode);
  World world(*compile_scene(scene));
  auto owned = std::make_unique<MpiPartition>(MPI_COMM_WORLD);
  MpiPartition& part = *owned;
  world.set_partition(std::move(owned));
  const double dt = 1e-4;
  // A step that fails (on every process alike: they agree) leaves nothing
  // worth timing: the first process says why, and no figures come.
  auto failed = [&part](const Status& e) {
    if (e && part.rank() == 0) std::fprintf(stderr, "wisp: error: %s\n", e->text().c_str());
    return e.has_value();
  };
  if (failed(world.step(dt))) return {};  // warm-up: spreads the block and touches every array

  BenchResult r;
  r.suite = "mpi";
  r.mode = cfg.mode == NeighbourMode::exact ? "exact" : "cell_average";
  r.smoothing_ratio = cfg.smoothing_ratio;
  r.threads = cfg.threads;
  r.ranks = part.size();
  r.repeats = std::max(1, cfg.repeats);
  r.particles = static_cast<std::size_t>(part.sum(world.particles().size()));
  std::vector<Profile> runs;
  std::vector<double> wall;
  const ExchangeTally before = part.tally();
  for (int k = 0; k < r.repeats; ++k) {
    world.reset_profile();
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    for (int s = 0; s < cfg.steps; ++s) {
      if (failed(world.step(dt))) return {};
    }
    MPI_Barrier(MPI_COMM_WORLD);
    wall.push_back((MPI_Wtime() - t0) / cfg.steps);
    runs.push_back(world.profile());
  }
  const Profile& median = bench::median_profile(runs);
  bench::fill_step_figures(r, median);
  // The step as the slowest process ran it, barrier to barrier.
  std::sort(wall.begin(), wall.end());
  r.step_ms = wall[wall.size() / 2] * 1e3;
  r.steps_per_second = 1e3 / r.step_ms;
  r.particle_steps_per_second = static_cast<double>(r.particles) * r.steps_per_second;
  const ExchangeTally& after = part.tally();
  const double steps = static_cast<double>(after.steps - before.steps);
  double sent[3] = {static_cast<double>(after.bytes_sent - before.bytes_sent) / steps,
                    static_cast<double>(after.messages_sent - before.messages_sent) / steps,
                    static_cast<double>(after.ghosts - before.ghosts) / steps};
  MPI_Allreduce(MPI_IN_PLACE, sent, 3, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  r.sent_bytes_per_step = sent[0];
  r.sent_messages_per_step = sent[1];
  r.ghosts_per_rank = sent[2];
  r.mean_neighbours = world.mean_neighbours();
  r.max_neighbours = world.max_neighbours();
  r.world_bytes_per_particle = static_cast<double>(world.memory_bytes()) * r.ranks / static_cast<double>(r.particles);
  return r;
}

}  // namespace wisp
