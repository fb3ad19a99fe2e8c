#include "wisp/bench.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run/bench_support.h"
#include "sim/neighbour_gather.h"
#include "wisp/run.h"
#include "wisp/scene_load.h"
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
  CompositionDef smoke;
  smoke.name = "smoke";
  scene.compositions = {smoke};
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

SceneDef air_block_scene(std::size_t particles, float smoothing_ratio, NeighbourMode mode) {
  const SceneDef block = block_scene(particles, smoothing_ratio, mode);
  const Vec3 hi = block.domain.max;
  nlohmann::json j = {
      {"name", "block in air"},
      {"domain", {{"min", {0, 0, 0}}, {"max", {hi.x, hi.y, hi.z}}, {"boundary", "closed"}}},
      {"ambient", {{"air", true}, {"gravity", {0, 0, 0}}, {"temperature", block.ambient.temperature}}},
      {"solver",
       {{"particle_spacing", block.solver.particle_spacing},
        {"smoothing_ratio", smoothing_ratio},
        {"neighbours", mode == NeighbourMode::exact ? "exact" : "cell_average"},
        {"turbulence", {{"amplitude", 0}}}}},
      {"compositions", {{"smoke", nlohmann::json::object()}}},
      {"emitters", nlohmann::json::array()},
  };
  Expected<SceneDef> s = parse_scene(j.dump(), "the air block");
  if (!s) throw std::logic_error("the air block is not a valid scene: " + s.error().text());
  return *s;
}

std::string build_kind() {
#ifdef WISP_NATIVE_BUILD
  return "native";
#else
  return "x86-64";
#endif
}

std::string query_path() { return gather_path_name(gather_path()); }

std::size_t peak_rss_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  }
  return 0;
}

void reset_peak_rss() {
  // "5" resets the peak resident set size the kernel reports (Linux 4.0 on).
  std::ofstream("/proc/self/clear_refs") << "5";
}

BenchResult run_block_bench(const BenchConfig& cfg) {
  set_threads(cfg.threads);
  reset_peak_rss();
  SceneDef scene = cfg.air ? air_block_scene(cfg.particles, cfg.smoothing_ratio, cfg.mode)
                           : block_scene(cfg.particles, cfg.smoothing_ratio, cfg.mode);
  if (!cfg.air) scene.solver.pressure_solver = cfg.solver;
  World world(*compile_scene(scene));  // no colliders: cannot fail
  BenchResult r;
  r.suite = "block";
  r.name = cfg.air ? "block (air)" : cfg.solver == PressureSolver::dfsph ? "block (dfsph)" : "block";
  r.mode = cfg.mode == NeighbourMode::exact ? "exact" : "cell_average";
  r.smoothing_ratio = cfg.smoothing_ratio;
  r.threads = cfg.threads;
  r.repeats = std::max(1, cfg.repeats);
  r.particles = world.particles().size();
  const double dt = 1e-4;
  // The warm-up step: first-touch allocation of all scratch.
  if (Status e = world.step(dt)) {
    r.failed = e->text();
    return r;
  }
  std::vector<Profile> runs;
  for (int k = 0; k < r.repeats; ++k) {
    world.reset_profile();
    for (int s = 0; s < cfg.steps; ++s) {
      if (Status e = world.step(dt)) {
        r.failed = e->text();
        return r;
      }
    }
    runs.push_back(world.profile());
  }
  const Profile& median = bench::median_profile(runs);
  bench::fill_step_figures(r, median);
  r.mean_neighbours = world.mean_neighbours();
  r.max_neighbours = world.max_neighbours();
  r.world_bytes_per_particle = static_cast<double>(world.memory_bytes()) / static_cast<double>(r.particles);
  r.rss_bytes_per_particle = static_cast<double>(peak_rss_bytes()) / static_cast<double>(r.particles);
  return r;
}

}  // namespace wisp
