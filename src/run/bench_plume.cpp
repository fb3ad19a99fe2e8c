// The plume benchmark: a scene run as a user runs it, adaptive time step and all.
#include <chrono>
#include <vector>

#include "run/bench_support.h"
#include "wisp/bench.h"
#include "wisp/run.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using Clock = std::chrono::steady_clock;

struct PlumeRun {
  Profile profile;
  double wall = 0, simulated = 0, particle_steps = 0;
  uint64_t steps = 0;
};

// Whole runs: every frame of the scene from t = 0.
PlumeRun whole_run(const std::shared_ptr<const CompiledScene>& compiled, double& neighbours, uint32_t& nmax,
                   double& world_bytes) {
  const SceneDef& scene = compiled->def();
  World world(compiled);
  PlumeRun run;
  const auto t0 = Clock::now();
  for (int f = 1; f <= scene.output.frames; ++f) {
    const uint64_t before = world.step_count();
    if (world.advance_to(static_cast<double>(f) / scene.output.fps)) break;
    run.particle_steps += static_cast<double>(world.step_count() - before) * static_cast<double>(world.particles().size());
  }
  run.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  run.simulated = world.time();
  run.steps = world.step_count();
  run.profile = world.profile();
  neighbours = world.mean_neighbours();
  nmax = world.max_neighbours();
  world_bytes = static_cast<double>(world.memory_bytes());
  return run;
}

// `steps` steps of the stable size from where the world is.
PlumeRun window(World& world, int steps) {
  PlumeRun run;
  world.reset_profile();
  const double start = world.time();
  const auto t0 = Clock::now();
  for (int s = 0; s < steps; ++s) {
    if (world.step(world.stable_dt())) break;
    run.particle_steps += static_cast<double>(world.particles().size());
    ++run.steps;
  }
  run.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  run.simulated = world.time() - start;
  run.profile = world.profile();
  return run;
}

}  // namespace

namespace {

BenchResult plume_result(const SceneDef& scene, int threads, std::vector<PlumeRun>& runs, double neighbours,
                         uint32_t nmax, double world_bytes) {
  BenchResult r;
  r.suite = "plume";
  r.name = scene.name;
  r.mode = scene.solver.neighbours == NeighbourMode::exact ? "exact" : "cell_average";
  r.smoothing_ratio = scene.solver.smoothing_ratio;
  r.threads = threads;
  r.repeats = static_cast<int>(runs.size());
  if (runs.empty()) return r;
  // The median by wall time per step; the wall time holds the time-step
  // choice too, which the stage profile does not.
  auto per_step = [](const PlumeRun& p) { return p.wall / static_cast<double>(std::max<uint64_t>(1, p.steps)); };
  std::sort(runs.begin(), runs.end(), [&](const PlumeRun& a, const PlumeRun& b) { return per_step(a) < per_step(b); });
  const PlumeRun& m = runs[runs.size() / 2];
  const auto steps_done = static_cast<double>(std::max<uint64_t>(1, m.steps));
  r.particles = static_cast<std::size_t>(m.particle_steps / steps_done);
  bench::fill_step_figures(r, m.profile);
  r.step_ms = per_step(m) * 1e3;
  r.steps_per_second = m.wall > 0 ? steps_done / m.wall : 0;
  r.particle_steps_per_second = m.wall > 0 ? m.particle_steps / m.wall : 0;
  r.wall_per_sim_second = m.simulated > 0 ? m.wall / m.simulated : 0;
  r.mean_neighbours = neighbours;
  r.max_neighbours = nmax;
  if (r.particles > 0) {
    r.world_bytes_per_particle = world_bytes / static_cast<double>(r.particles);
    r.rss_bytes_per_particle = static_cast<double>(peak_rss_bytes()) / static_cast<double>(r.particles);
  }
  return r;
}

}  // namespace

BenchResult run_plume_bench(const std::shared_ptr<const CompiledScene>& scene, int threads, int repeats) {
  set_threads(threads);
  reset_peak_rss();
  std::vector<PlumeRun> runs;
  double neighbours = 0, world_bytes = 0;
  uint32_t nmax = 0;
  for (int k = 0; k < std::max(1, repeats); ++k) runs.push_back(whole_run(scene, neighbours, nmax, world_bytes));
  return plume_result(scene->def(), threads, runs, neighbours, nmax, world_bytes);
}

std::vector<BenchResult> run_steady_plume_bench(const std::shared_ptr<const CompiledScene>& scene,
                                                const std::vector<int>& threads, int repeats, double warmup_seconds,
                                                int steps) {
  std::vector<BenchResult> out;
  set_threads(threads.empty() ? 1 : threads.back());
  reset_peak_rss();
  World world(scene);
  if (world.advance_to(warmup_seconds)) return out;
  for (const int t : threads) {
    set_threads(t);
    std::vector<PlumeRun> runs;
    for (int k = 0; k < std::max(1, repeats); ++k) runs.push_back(window(world, steps));
    out.push_back(plume_result(scene->def(), t, runs, world.mean_neighbours(), world.max_neighbours(),
                               static_cast<double>(world.memory_bytes())));
  }
  return out;
}

}  // namespace wisp
