// wisp bench [--particles N] [--steps K] [--threads T] [--repeats R]
// The block benchmark at smoothing ratios 1.5 and 1.0, in both neighbour
// modes, with 1 and T threads.
#include <omp.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "commands.h"
#include "wisp/bench.h"

namespace wisp::cli {
namespace {

struct BenchArgs {
  std::size_t particles = 100000;
  int steps = 10;
  int threads = 0;
  int repeats = 5;
};

int bench(const BenchArgs& a) {
  const int most = a.threads > 0 ? a.threads : omp_get_num_procs();
  std::vector<int> threads{1};
  if (most > 1) threads.push_back(most);
  std::printf("block benchmark: ~%zu particles, %d steps x %d repeats (medians), Release build\n", a.particles,
              a.steps, a.repeats);
  std::printf("%-12s %5s %3s %9s %8s %9s %8s %8s %8s %8s %8s %10s %8s %8s\n", "mode", "ratio", "thr", "particles",
              "nbrs", "nbrs max", "step ms", "grid", "density", "forces", "int+col", "Mpart-st/s", "B/part", "RSS B/p");
  for (const float ratio : {1.5f, 1.0f}) {
    for (const NeighbourMode mode : {NeighbourMode::exact, NeighbourMode::cell_average}) {
      for (const int t : threads) {
        BenchConfig cfg;
        cfg.particles = a.particles;
        cfg.steps = a.steps;
        cfg.repeats = a.repeats;
        cfg.threads = t;
        cfg.smoothing_ratio = ratio;
        cfg.mode = mode;
        const BenchResult r = run_block_bench(cfg);
        auto ms = [&](Stage s) { return r.stage_ms[static_cast<int>(s)]; };
        std::printf("%-12s %5.2f %3d %9zu %8.1f %9u %8.2f %8.2f %8.2f %8.2f %8.2f %10.2f %8.0f %8.0f\n",
                    mode == NeighbourMode::exact ? "exact" : "cell_average", ratio, t, r.particles,
                    r.mean_neighbours, r.max_neighbours, r.step_ms, ms(Stage::grid) + ms(Stage::emit),
                    ms(Stage::density), ms(Stage::forces),
                    ms(Stage::integrate) + ms(Stage::collide) + ms(Stage::retire),
                    r.particle_steps_per_second / 1e6, r.world_bytes_per_particle, r.rss_bytes_per_particle);
        std::fflush(stdout);
      }
    }
  }
  std::printf("grid = grid build and sort; int+col = integration, collisions and retirement; nbrs include the\n"
              "particle itself; B/part = arrays held by the world; RSS B/p = process peak memory / particles\n");
  return exit_ok;
}

}  // namespace

void add_bench(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Time the solver on a block of particles at rest");
  cmd->add_option("--particles", args->particles, "Particles in the block (default 100000)")
      ->check(CLI::Range(std::size_t{8}, std::size_t{50000000}));
  cmd->add_option("--steps", args->steps, "Timed steps per repeat (default 10)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", args->threads, "Most threads to time (default: every core); 1 is always timed")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--repeats", args->repeats, "Repeats; figures are medians (default 5)")->check(CLI::Range(1, 1000));
  cmd->callback([args, &exit_code] { exit_code = bench(*args); });
}

}  // namespace wisp::cli
