// The neighbour-search benchmark: grid build and sort, then one query per
// particle, as the density and force passes each make.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "core/rng.h"
#include "run/bench_support.h"
#include "sim/grid.h"
#include "sim/neighbour_gather.h"
#include "wisp/bench.h"
#include "wisp/particles.h"
#include "wisp/run.h"

namespace wisp {
namespace {

using Clock = std::chrono::steady_clock;
constexpr float kSpacing = 0.01f;

// A lattice at the block's spacing, or (clustered) half of it spread
// uniformly over the same box and half in four Gaussian blobs.
std::vector<Vec3> positions(std::size_t n, bool clustered) {
  const auto side = static_cast<std::size_t>(std::max(2.0, std::round(std::cbrt(static_cast<double>(n)))));
  const float box = static_cast<float>(side) * kSpacing;
  std::vector<Vec3> p;
  p.reserve(n);
  Pcg32 rng(2026, 0);
  if (!clustered) {
    for (std::size_t k = 0; p.size() < n; ++k) {
      const std::size_t i = k % side, j = (k / side) % side, l = k / (side * side);
      p.push_back({static_cast<float>(i) * kSpacing, static_cast<float>(j) * kSpacing, static_cast<float>(l) * kSpacing});
    }
    return p;
  }
  const Vec3 centres[4] = {{0.3f * box, 0.3f * box, 0.3f * box}, {0.7f * box, 0.4f * box, 0.6f * box},
                           {0.4f * box, 0.75f * box, 0.5f * box}, {0.6f * box, 0.6f * box, 0.2f * box}};
  const float sigma = 0.08f * box;
  while (p.size() < n / 2) p.push_back({rng.uniform(0, box), rng.uniform(0, box), rng.uniform(0, box)});
  while (p.size() < n) {
    const Vec3 c = centres[p.size() % 4];
    // Box-Muller, three normals from two pairs.
    auto normal = [&rng] {
      const float u = std::max(rng.uniform(0, 1), 1e-7f), v = rng.uniform(0, 1);
      return std::sqrt(-2.0f * std::log(u)) * std::cos(6.2831853f * v);
    };
    p.push_back({c.x + sigma * normal(), c.y + sigma * normal(), c.z + sigma * normal()});
  }
  return p;
}

}  // namespace

BenchResult run_search_bench(std::size_t n, bool clustered, int threads, int repeats) {
  set_threads(threads);
  reset_peak_rss();
  Particles P;
  {
    const std::vector<Vec3> pts = positions(n, clustered);
    P.resize(pts.size());
    const auto& c = P.core();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      P.f32(c.x)[i] = pts[i].x;
      P.f32(c.y)[i] = pts[i].y;
      P.f32(c.z)[i] = pts[i].z;
    }
  }
  const auto& c = P.core();
  const float support = 2.0f * kSpacing;
  Grid grid;
  GridScratch scratch;
  std::vector<std::vector<uint32_t>> buffers(static_cast<std::size_t>(omp_get_max_threads()));
  build_grid(P, support, grid, scratch);  // warm-up: the first sort of lattice order

  BenchResult r;
  r.suite = "search";
  r.name = clustered ? "clustered" : "uniform";
  r.smoothing_ratio = 1.0f;
  r.threads = threads;
  r.repeats = std::max(1, repeats);
  r.particles = P.size();
  std::vector<double> grid_ms, query_ms, total_ms;
  Pcg32 rng(7, 0);
  for (int k = 0; k < r.repeats; ++k) {
    // Move every particle by up to a quarter spacing: some change cells, as
    // in a step of a moving fluid.
    float* x = P.f32(c.x).data();
    float* y = P.f32(c.y).data();
    float* z = P.f32(c.z).data();
    const float a = 0.25f * kSpacing;
    for (std::size_t i = 0; i < P.size(); ++i) {
      x[i] += rng.uniform(-a, a); y[i] += rng.uniform(-a, a); z[i] += rng.uniform(-a, a);
    }
    const auto t0 = Clock::now();
    build_grid(P, support, grid, scratch);
    const auto t1 = Clock::now();
    uint64_t sum = 0;
    uint32_t most = 0;
    const auto count = static_cast<uint32_t>(P.size());
    x = P.f32(c.x).data(); y = P.f32(c.y).data(); z = P.f32(c.z).data();
#pragma omp parallel reduction(+ : sum) reduction(max : most)
    {
      std::vector<uint32_t>& buf = buffers[static_cast<std::size_t>(omp_get_thread_num())];
      NeighbourQuery query(grid, scratch, x, y, z, support * support);
#pragma omp for schedule(static)
      for (uint32_t i = 0; i < count; ++i) {
        const uint32_t found = query.gather(i, buf);
        sum += found;
        most = std::max(most, found);
      }
    }
    const auto t2 = Clock::now();
    grid_ms.push_back(std::chrono::duration<double>(t1 - t0).count() * 1e3);
    query_ms.push_back(std::chrono::duration<double>(t2 - t1).count() * 1e3);
    total_ms.push_back(std::chrono::duration<double>(t2 - t0).count() * 1e3);
    r.mean_neighbours = static_cast<double>(sum) / static_cast<double>(std::max<std::size_t>(1, P.size()));
    r.max_neighbours = most;
  }
  r.search_ms = bench::median(total_ms);
  r.search_grid_ms = bench::median(grid_ms);
  r.search_query_ms = bench::median(query_ms);
  r.step_ms = r.search_ms;
  r.particle_steps_per_second = r.search_ms > 0 ? static_cast<double>(r.particles) / (r.search_ms * 1e-3) : 0;
  std::size_t bytes = P.memory_bytes() + scratch.keys.capacity() * 4 * 4 + scratch.permute.capacity() +
                      (grid.begin.capacity() + grid.end.capacity()) * 4;
  for (const auto& b : buffers) bytes += b.capacity() * 4;
  r.world_bytes_per_particle = static_cast<double>(bytes) / static_cast<double>(r.particles);
  r.rss_bytes_per_particle = static_cast<double>(peak_rss_bytes()) / static_cast<double>(r.particles);
  return r;
}

struct GridBuildTimer::State {
  Particles particles;
  float support;
  Grid grid;
  GridScratch scratch;
};

GridBuildTimer::GridBuildTimer(const Particles& particles, float support)
    : state_(std::make_unique<State>(State{particles, support, {}, {}})) {}
GridBuildTimer::~GridBuildTimer() = default;
void GridBuildTimer::build() { build_grid(state_->particles, state_->support, state_->grid, state_->scratch); }
std::size_t GridBuildTimer::particles() const { return state_->particles.size(); }

}  // namespace wisp
