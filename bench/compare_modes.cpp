// How far the cell_average mode is from exact SPH on the default scene, and
// how much faster: centroid, spread and particle count after each second of
// simulated time, and the wall time of each mode. Figures for docs/validation.md.
// Run: build/bench/wisp_compare_modes [seconds]
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "source_tree.h"
#include "wisp/run.h"
#include "wisp/scene_load.h"
#include "wisp/world.h"

namespace {

struct Snapshot {
  double t, cx, cy, cz, spread;
  std::size_t n;
};

Snapshot snapshot(const wisp::World& w) {
  const auto& P = w.particles();
  const auto& c = P.core();
  Snapshot s{w.time(), 0, 0, 0, 0, P.size()};
  for (std::size_t i = 0; i < P.size(); ++i) { s.cx += P.f32(c.x)[i]; s.cy += P.f32(c.y)[i]; s.cz += P.f32(c.z)[i]; }
  const double n = std::max<double>(1, static_cast<double>(P.size()));
  s.cx /= n; s.cy /= n; s.cz /= n;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double dx = P.f32(c.x)[i] - s.cx, dy = P.f32(c.y)[i] - s.cy, dz = P.f32(c.z)[i] - s.cz;
    s.spread += dx * dx + dy * dy + dz * dz;
  }
  s.spread = std::sqrt(s.spread / n);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int seconds = argc > 1 ? std::atoi(argv[1]) : 3;
  auto scene = wisp::load_scene_file(std::string(wisp::source_dir()) + "/scenes/default.json");
  if (!scene) {
    fmt::print(stderr, "wisp: error: {}\n", scene.error().text());
    return 2;
  }
  wisp::set_threads(0);
  std::vector<std::vector<Snapshot>> runs;
  std::vector<double> wall;
  for (auto mode : {wisp::NeighbourMode::exact, wisp::NeighbourMode::cell_average}) {
    scene->solver.neighbours = mode;
    wisp::World w(*wisp::compile_scene(*scene));
    std::vector<Snapshot> snaps;
    const auto t0 = std::chrono::steady_clock::now();
    double step_seconds = 0;
    for (int s = 1; s <= seconds; ++s) {
      if (auto e = w.advance_to(s)) {
        fmt::print(stderr, "wisp: error: {}\n", e->text());
        return 3;
      }
      snaps.push_back(snapshot(w));
    }
    step_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    runs.push_back(snaps);
    wall.push_back(step_seconds);
    fmt::print("{}: {} steps, {:.2f} s wall ({:.3f} ms per step; density {:.2f}, forces {:.2f} ms)\n",
               mode == wisp::NeighbourMode::exact ? "exact" : "cell_average", w.step_count(), step_seconds,
               1e3 * step_seconds / static_cast<double>(w.step_count()),
               1e3 * w.profile()[wisp::Stage::density] / static_cast<double>(w.step_count()),
               1e3 * w.profile()[wisp::Stage::forces] / static_cast<double>(w.step_count()));
  }
  fmt::print("{:>4} {:>8} {:>8} | {:>24} {:>8} | {:>24} {:>8} | {:>9} {:>9}\n", "t s", "n exact", "n cell",
             "centroid exact (m)", "spread", "centroid cell_average", "spread", "|dc| m", "spread %");
  for (std::size_t k = 0; k < runs[0].size(); ++k) {
    const Snapshot &a = runs[0][k], &b = runs[1][k];
    const double dc = std::sqrt((a.cx - b.cx) * (a.cx - b.cx) + (a.cy - b.cy) * (a.cy - b.cy) + (a.cz - b.cz) * (a.cz - b.cz));
    fmt::print("{:4.1f} {:8} {:8} | ({:6.3f}, {:6.3f}, {:6.3f}) {:8.3f} | ({:6.3f}, {:6.3f}, {:6.3f}) {:8.3f} | {:9.3f} {:+8.1f}%\n",
               a.t, a.n, b.n, a.cx, a.cy, a.cz, a.spread, b.cx, b.cy, b.cz, b.spread, dc,
               100.0 * (b.spread - a.spread) / a.spread);
  }
  fmt::print("cell_average is {:.2f}x faster over the whole run\n", wall[0] / wall[1]);
  return 0;
}
