// Google Benchmark suite: the grid build alone and the whole step on the
// block scene, per neighbour mode, smoothing ratio and particle count.
// Run: build/bench/wisp_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include "wisp/bench.h"
#include "wisp/run.h"
#include "wisp/scene_load.h"
#include "wisp/world.h"

namespace wisp {
namespace {

void BM_GridBuild(benchmark::State& state) {
  set_threads(static_cast<int>(state.range(1)));
  World world(*compile_scene(block_scene(static_cast<std::size_t>(state.range(0)), 1.5f, NeighbourMode::exact)));
  GridBuildTimer grid(world.particles(), world.scene().solver.support());
  for (auto _ : state) grid.build();
  state.counters["particles"] = static_cast<double>(grid.particles());
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(grid.particles()));
}
BENCHMARK(BM_GridBuild)->ArgsProduct({{100000, 1000000}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Step(benchmark::State& state) {
  const auto mode = state.range(1) ? NeighbourMode::cell_average : NeighbourMode::exact;
  const float ratio = static_cast<float>(state.range(2)) / 10.0f;
  set_threads(static_cast<int>(state.range(3)));
  World world(*compile_scene(block_scene(static_cast<std::size_t>(state.range(0)), ratio, mode)));
  if (world.step(1e-4)) state.SkipWithError("diverged");
  for (auto _ : state) {
    if (world.step(1e-4)) state.SkipWithError("diverged");
  }
  const auto n = static_cast<double>(world.particles().size());
  state.counters["particles"] = n;
  state.counters["neighbours"] = world.mean_neighbours();
  state.counters["bytes_per_particle"] = static_cast<double>(world.memory_bytes()) / n;
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
}
// particles, cell_average?, 10 x smoothing ratio, threads
BENCHMARK(BM_Step)
    ->ArgsProduct({{20000, 100000}, {0, 1}, {15, 10}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace wisp
