// The spatial grid: neighbour sets equal brute force, sorting keeps every particle.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "core/rng.h"
#include "sim/grid.h"
#include "sim/neighbour_gather.h"
#include "wisp/particles.h"

namespace wisp {
namespace {

void fill(Particles& P, const std::vector<Vec3>& pts) {
  P.resize(pts.size());
  const auto& c = P.core();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    P.f32(c.x)[i] = pts[i].x;
    P.f32(c.y)[i] = pts[i].y;
    P.f32(c.z)[i] = pts[i].z;
    P.u32(c.id)[i] = static_cast<uint32_t>(i);
  }
}

// Particles at `pts`, sorted into a grid of cells `support` wide, with
// pointers to their sorted positions.
struct SortedCloud {
  Particles P;
  Grid g;
  GridScratch scratch;
  const float *x = nullptr, *y = nullptr, *z = nullptr;

  SortedCloud(const std::vector<Vec3>& pts, float support) {
    fill(P, pts);
    build_grid(P, support, g, scratch);
    const auto& c = P.core();
    x = P.f32(c.x).data();
    y = P.f32(c.y).data();
    z = P.f32(c.z).data();
  }
};

// For each particle id, the ids within `support`, by the grid and by brute force.
void expect_same_neighbours(std::vector<Vec3> pts, float support) {
  Particles P;
  fill(P, pts);
  Grid g;
  GridScratch scratch;
  build_grid(P, support, g, scratch);
  const auto& c = P.core();
  const float* x = P.f32(c.x).data();
  const float* y = P.f32(c.y).data();
  const float* z = P.f32(c.z).data();
  const uint32_t* id = P.u32(c.id).data();
  const float r2max = support * support;

  std::set<uint32_t> seen;
  for (uint32_t i = 0; i < P.size(); ++i) seen.insert(id[i]);
  ASSERT_EQ(seen.size(), pts.size()) << "sorting lost or duplicated particles";

  for (uint32_t i = 0; i < P.size(); ++i) {
    std::vector<uint32_t> grid_ids, brute_ids;
    for_each_neighbour(g, x, y, z, i, r2max, [&](uint32_t j, float, float, float, float) { grid_ids.push_back(id[j]); });
    for (uint32_t j = 0; j < P.size(); ++j) {
      const float dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
      if (dx * dx + dy * dy + dz * dz < r2max) brute_ids.push_back(id[j]);
    }
    std::sort(grid_ids.begin(), grid_ids.end());
    std::sort(brute_ids.begin(), brute_ids.end());
    ASSERT_EQ(grid_ids, brute_ids) << "particle id " << id[i];
  }
}

TEST(Grid, RandomParticlesMatchBruteForce) {
  Pcg32 rng(42, 0);
  std::vector<Vec3> pts;
  for (int i = 0; i < 3000; ++i) pts.push_back({rng.uniform(-1, 1), rng.uniform(0, 0.5f), rng.uniform(-0.3f, 0.3f)});
  expect_same_neighbours(pts, 0.08f);
}

TEST(Grid, ParticlesOnCellFacesAndFarOutside) {
  // Points exactly on multiples of the support (cell faces) and a few far
  // away: the grid covers wherever the particles are, not a domain.
  const float s = 0.05f;
  std::vector<Vec3> pts;
  auto f = [](int v) { return static_cast<float>(v); };
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 4; ++k) pts.push_back({f(i) * s, f(j) * s, f(k) * s});
  for (int i = 0; i < 8; ++i) pts.push_back({f(i) * s * 0.5f, 0.0f, 0.0f});
  pts.push_back({-40.0f, 3.0f, 7.0f});
  pts.push_back({-40.0f + 0.5f * s, 3.0f, 7.0f});
  pts.push_back({25.0f, -9.0f, 0.0f});
  expect_same_neighbours(pts, s);
}

TEST(Grid, DuplicatePositionsAndSingleParticle) {
  expect_same_neighbours({{0.1f, 0.2f, 0.3f}}, 0.1f);
  expect_same_neighbours({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0.05f, 0, 0}}, 0.1f);
}

TEST(Grid, SortPutsNearbyParticlesNearInMemory) {
  // After the sort, each cell's particles form one contiguous run.
  Pcg32 rng(7, 0);
  std::vector<Vec3> pts;
  for (int i = 0; i < 5000; ++i) pts.push_back({rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)});
  Particles P;
  fill(P, pts);
  Grid g;
  GridScratch scratch;
  build_grid(P, 0.1f, g, scratch);
  const auto& c = P.core();
  std::size_t covered = 0;
  for (std::size_t cell = 0; cell < g.cell_count(); ++cell) {
    for (uint32_t n = g.begin[cell]; n < g.end[cell]; ++n) {
      const std::size_t own = g.linear(g.coord(P.f32(c.x)[n], 0), g.coord(P.f32(c.y)[n], 1), g.coord(P.f32(c.z)[n], 2));
      ASSERT_EQ(own, cell);
    }
    covered += g.end[cell] - g.begin[cell];
  }
  EXPECT_EQ(covered, pts.size());
}

TEST(Grid, EveryGatherPathFindsTheSameNeighboursInTheSameOrder) {
  // A dense clump inside sparse smoke, so spans run from empty to long and
  // their lengths are not multiples of the vector width.
  Pcg32 rng(11, 0);
  std::vector<Vec3> pts;
  for (int i = 0; i < 4000; ++i) pts.push_back({rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)});
  for (int i = 0; i < 3000; ++i) pts.push_back({rng.uniform(0.4f, 0.45f), rng.uniform(0.5f, 0.52f), rng.uniform(0, 1)});
  const float support = 0.06f;
  const SortedCloud cloud(pts, support);
  const Grid& g = cloud.g;
  const float *x = cloud.x, *y = cloud.y, *z = cloud.z;
  int paths = 0;
  for (const GatherPath path : {GatherPath::scalar, GatherPath::avx2, GatherPath::avx512}) {
    if (!gather_path_supported(path)) continue;
    ++paths;
    for (uint32_t i = 0; i < cloud.P.size(); ++i) {
      const NeighbourSpans s = neighbour_spans(g, x[i], y[i], z[i]);
      std::vector<uint32_t> got(s.total + 16), want;
      got.resize(gather_in_spans(path, s, x, y, z, x[i], y[i], z[i], support * support, got.data()));
      for_each_neighbour(g, x, y, z, i, support * support,
                         [&](uint32_t j, float, float, float, float) { want.push_back(j); });
      ASSERT_EQ(got, want) << gather_path_name(path) << ", particle " << i;
    }
  }
  EXPECT_GE(paths, 1);
}

TEST(Grid, QueryReusesSpansOnlyWithinOneCell) {
  // Consecutive particles of different cells must not share spans: the
  // query's neighbours equal brute force for every particle in sorted order.
  Pcg32 rng(5, 0);
  std::vector<Vec3> pts;
  for (int i = 0; i < 3000; ++i) pts.push_back({rng.uniform(0, 0.6f), rng.uniform(0, 0.6f), rng.uniform(0, 0.3f)});
  const float support = 0.05f;
  const SortedCloud cloud(pts, support);
  const float *x = cloud.x, *y = cloud.y, *z = cloud.z;
  const auto n_particles = static_cast<uint32_t>(cloud.P.size());
  NeighbourQuery query(cloud.g, cloud.scratch, x, y, z, support * support);
  std::vector<uint32_t> buf;
  for (uint32_t i = 0; i < n_particles; ++i) {
    const uint32_t n = query.gather(i, buf);
    std::vector<uint32_t> got(buf.begin(), buf.begin() + n), want;
    for (uint32_t j = 0; j < n_particles; ++j) {
      const float dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
      if (dx * dx + dy * dy + dz * dz < support * support) want.push_back(j);
    }
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, want) << "particle " << i;
  }
}

}  // namespace
}  // namespace wisp
