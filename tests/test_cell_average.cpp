// The cell_average neighbour mode (the original design's approximation) runs
// the default scene and stays close to exact SPH.
#include <gtest/gtest.h>

#include "support.h"
#include "wisp/world.h"

namespace wisp {
namespace {

struct Summary {
  Vec3 centroid;
  double spread = 0;  // rms distance from the centroid
  std::size_t particles = 0;
};

Summary simulate(NeighbourMode mode, double seconds) {
  auto scene = load_scene_file(test::source_path("scenes/default.json"));
  EXPECT_TRUE(scene);
  scene->solver.neighbours = mode;
  World w(test::compiled(*scene));
  EXPECT_FALSE(w.advance_to(seconds));
  const auto& P = w.particles();
  const auto& c = P.core();
  Summary s;
  s.particles = P.size();
  double sx = 0, sy = 0, sz = 0;
  for (std::size_t i = 0; i < P.size(); ++i) { sx += P.f32(c.x)[i]; sy += P.f32(c.y)[i]; sz += P.f32(c.z)[i]; }
  const auto n = static_cast<double>(P.size());
  s.centroid = {static_cast<float>(sx / n), static_cast<float>(sy / n), static_cast<float>(sz / n)};
  double r2 = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 d = Vec3{P.f32(c.x)[i], P.f32(c.y)[i], P.f32(c.z)[i]} - s.centroid;
    r2 += dot(d, d);
  }
  s.spread = std::sqrt(r2 / n);
  return s;
}

TEST(CellAverage, RunsTheDefaultSceneCloseToExact) {
  const Summary exact = simulate(NeighbourMode::exact, 1.0);
  const Summary approx = simulate(NeighbourMode::cell_average, 1.0);
  ASSERT_GT(approx.particles, 2000u);
  // The plume rises in both modes...
  EXPECT_GT(approx.centroid.y, 0.4f);
  // ...to about the same place and size (docs/validation.md has the figures).
  EXPECT_LT(length(approx.centroid - exact.centroid), 0.15f);
  EXPECT_NEAR(approx.spread, exact.spread, 0.3 * exact.spread);
}

}  // namespace
}  // namespace wisp
