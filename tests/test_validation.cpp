// The validation experiments (validation/experiments.h), shorter than
// docs/validation.md's runs, held to the bands theory and experiment allow.
#include <gtest/gtest.h>

#include <cstdio>

#include "support.h"
#include "validation/experiments.h"

namespace wisp {
namespace {

SceneDef validation_scene(const std::string& name) {
  auto s = load_scene_file(test::source_path("scenes/validation/" + name));
  EXPECT_TRUE(s) << s.error().text();
  return s ? *s : SceneDef{};
}

TEST(Validation, AStableTwoLayerStackKeepsItsInterfaceForFiveSeconds) {
  const SceneDef scene = validation_scene("two_layer.json");
  const auto r = validation::two_layer(scene, 5.0);
  const double s = scene.solver.particle_spacing;
  std::printf("two layers: largest crossing %.4f m, largest move %.4f m (spacing %.3f m)\n", r.largest_crossing,
              r.largest_move, s);
  EXPECT_LT(r.largest_crossing, 2 * s);
  ASSERT_EQ(r.history.rows.size(), 51u);
}

TEST(Validation, HeavyFogSpreadsAsAGravityCurrentAtAFroudeNumberNearOne) {
  const auto r = validation::gravity_current(validation_scene("gravity_current.json"), 2.5);
  std::printf("gravity current: g' %.3f m/s^2, depth %.4f m, speed %.3f m/s, Fr %.3f (on the lock height %.3f)\n",
              r.reduced_gravity, r.depth, r.speed, r.froude, r.froude_lock);
  EXPECT_GT(r.speed, 0.05);
  // Benjamin (1968) and Huppert & Simpson (1980): Fr 0.7-1.19 on the
  // current's depth, 1.19 in a deep ambient, which an ambient that is not
  // simulated is. On the lock's height that is Fr sqrt(h / H): about 0.5 for
  // a full-depth lock, about 0.85 here, where the front is about half the
  // lock's height. The band allows for a particle current's coarse head.
  EXPECT_GT(r.froude, 0.6);
  EXPECT_LT(r.froude, 1.5);
  EXPECT_GT(r.froude_lock, 0.3);
  EXPECT_LT(r.froude_lock, 1.0);
}

TEST(Validation, AHotSourceMakesAPlumeThatWidensWithHeight) {
  const auto r = validation::plume(validation_scene("plume.json"), 5.0, 3.0);
  std::printf("plume: db/dz %.3f, alpha %.3f, virtual origin %.2f m\n", r.spreading_rate, r.alpha, r.origin);
  // Morton, Taylor & Turner: db/dz = 6 alpha / 5, about 0.12 for alpha 0.1.
  EXPECT_GT(r.spreading_rate, 0.05);
  EXPECT_LT(r.spreading_rate, 0.25);
}

TEST(Validation, AThermalGrowsAsItRises) {
  const auto r = validation::thermal(validation_scene("thermal.json"), 1.2);
  std::printf("thermal: r/z %.3f, z ~ t^%.2f\n", r.radius_over_height, r.height_exponent);
  ASSERT_GT(r.path.rows.size(), 10u);
  EXPECT_GT(r.path.rows.back()[1], r.path.rows.front()[1] + 0.5);  // it rises
  EXPECT_GT(r.radius_over_height, 0.03);                           // and widens as it does
}

}  // namespace
}  // namespace wisp
