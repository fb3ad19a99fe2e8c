#include "wisp/bench.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "wisp/run.h"
#include "wisp/world.h"

namespace wisp {

SceneDef block_scene(std::size_t particles, float smoothing_ratio, NeighbourMode mode) {
  const float s = 0.01f;
  const auto side = static_cast<int>(std::max(2.0, std::round(std::cbrt(static_cast<double>(particles)))));
  const int nz = static_cast<int>(std::max<std::size_t>(2, (particles + side * side / 2) / (side * side)));
  SceneDef scene;
  scene.name = "block";
  scene.domain.min = {0, 0, 0};
  scene.domain.max = {static_cast<float>(side) * s, static_cast<float>(side) * s, static_cast<float>(nz) * s};
  scene.domain.boundary = Boundary::closed;
  scene.ambient.gravity = {0, 0, 0};
  scene.solver.particle_spacing = s;
  scene.solver.smoothing_ratio = smoothing_ratio;
  scene.solver.turbulence.amplitude = 0;
  scene.solver.drag = 0;
  scene.solver.neighbours = mode;
  scene.compositions = {CompositionDef{"smoke", {0.8f, 0.8f, 0.8f}}};
  EmitterDef e;
  e.mode = EmitMode::burst;
  e.shape.type = ShapeType::box;
  e.shape.center = (scene.domain.min + scene.domain.max) * 0.5f;
  e.shape.size = scene.domain.max - scene.domain.min;
  e.temperature = scene.ambient.temperature;
  e.lifetime = 1e9f;
  scene.emitters = {e};
  return scene;
}

std::size_t peak_rss_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  }
  return 0;
}

BenchResult run_block_bench(const BenchConfig& cfg) {
  set_threads(cfg.threads);
  World world(block_scene(cfg.particles, cfg.smoothing_ratio, cfg.mode));
  const double dt = 1e-4;
  if (world.step(dt)) return {};  // warm-up: first-touch allocation of all scratch

  BenchResult r;
  r.particles = world.particles().size();
  std::vector<std::pair<double, Profile>> runs;
  for (int k = 0; k < std::max(1, cfg.repeats); ++k) {
    world.reset_profile();
    for (int s = 0; s < cfg.steps; ++s) {
      if (world.step(dt)) break;
    }
    const Profile& p = world.profile();
    runs.emplace_back(p.total() / static_cast<double>(std::max<uint64_t>(1, p.steps)), p);
  }
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const auto& [median, prof] = runs[runs.size() / 2];
  r.step_ms = median * 1e3;
  for (int s = 0; s < static_cast<int>(Stage::count); ++s) {
    r.stage_ms[s] = prof.seconds[s] / static_cast<double>(std::max<uint64_t>(1, prof.steps)) * 1e3;
  }
  r.mean_neighbours = world.mean_neighbours();
  r.max_neighbours = world.max_neighbours();
  r.particle_steps_per_second = median > 0 ? static_cast<double>(r.particles) / median : 0;
  r.world_bytes_per_particle = static_cast<double>(world.memory_bytes()) / static_cast<double>(r.particles);
  r.rss_bytes_per_particle = static_cast<double>(peak_rss_bytes()) / static_cast<double>(r.particles);
  return r;
}

}  // namespace wisp
