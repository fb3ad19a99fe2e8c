// The validation experiments (validation/experiments.h), shorter than
// docs/validation.md's runs. The references and bands are validation/checks.cpp's.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "support.h"
#include "validation/checks.h"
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

// The gravity current and the thermal fail their references in
// validation/checks.cpp while the ambient air is not simulated
// (docs/validation.md gives the figures); what is held here is what they
// must do regardless: the fog runs out along the floor, slower than into
// vacuum, and the burst rises and widens.
TEST(Validation, HeavyFogRunsAlongTheFloorNoFasterThanADamBreakIntoVacuum) {
  const auto r = validation::gravity_current(validation_scene("gravity_current.json"), 2.5);
  std::printf("gravity current: g' %.3f m/s^2 (as applied), speed %.3f m/s, Fr on the lock %.3f (Ritter 2)\n",
              r.reduced_gravity, r.speed, r.froude_lock);
  EXPECT_GT(r.speed, 0.05);
  EXPECT_LT(r.froude_lock, 2.0 * 1.2);
}

// Air mode: a full-depth lock of air 20 K colder than the ambient, in a
// channel 0.1 m deep at 1 cm (tests/scenes/gravity_current_air_small.json;
// the full-size run is scenes/validation/gravity_current_air.json). The band
// is validation/checks.cpp's, Shin, Dalziel & Linden's (2004) 0.42-0.52,
// and the air above the current flows back toward the lock.
TEST(Validation, AColdLockInAirRunsAtTheFroudeNumberOfExperiments) {
  auto s = load_scene_file(test::source_path("tests/scenes/gravity_current_air_small.json"));
  ASSERT_TRUE(s) << s.error().text();
  const auto r = validation::gravity_current(*s, 4.0);
  std::printf("gravity current in air: g' %.3f m/s^2, speed %.3f m/s, Fr %.3f (0.42-0.52), return flow %.3f m/s\n",
              r.reduced_gravity, r.speed, r.froude_lock, r.return_flow);
  EXPECT_GE(r.froude_lock, 0.42);
  EXPECT_LE(r.froude_lock, 0.52);
  EXPECT_LT(r.return_flow, -0.2 * r.speed);
}

// Air mode: a sphere 30 % lighter than the air, from rest, 6 cm at 2 cm
// (tests/scenes/thermal_air_small.json; full size in
// scenes/validation/thermal_air.json). Its spreading is held to
// validation/checks.cpp's band; its rise fails its exponent at full size
// (docs/validation.md), so what is held here is that it rises: six initial
// radii in 1.2 s (the small box's ceiling stops it short of the window's 8).
TEST(Validation, AWarmSphereInAirRisesAndSpreadsAsAThermal) {
  auto s = load_scene_file(test::source_path("tests/scenes/thermal_air_small.json"));
  ASSERT_TRUE(s) << s.error().text();
  const auto r = validation::thermal(*s, 1.2);
  const double r0 = s->emitters.at(0).shape.radius;
  std::printf("thermal in air: dr/dz %.3f (0.17-0.33), z ~ t^%.2f (0.4-0.6), rise %.3f m\n", r.radius_over_height,
              r.height_exponent, r.path.rows.back()[1] - r.path.rows.front()[1]);
  EXPECT_GT(r.path.rows.back()[1] - r.path.rows.front()[1], 6 * r0);
  EXPECT_GE(r.radius_over_height, 0.17);
  EXPECT_LE(r.radius_over_height, 0.33);
}

// Air mode: the plume of scenes/validation/plume_air.json at 2.5 cm
// (tests/scenes/plume_air_small.json, its rate scaled to the same volume
// flux), averaged over the same 3-6 s and fitted over the same window. Its
// entrainment coefficient is held to validation/checks.cpp's band; its
// centreline exponent fails at full size (docs/validation.md), so what is
// held of the speed is that the hot fluid rises through every slab of the
// window.
TEST(Validation, AHotDiscInAirMakesAPlumeThatEntrainsAsExperimentsDo) {
  auto s = load_scene_file(test::source_path("tests/scenes/plume_air_small.json"));
  ASSERT_TRUE(s) << s.error().text();
  const auto r = validation::plume(*s, 6.0, 3.0);
  std::vector<validation::Check> checks = validation::declared_checks();
  const validation::Check& band = validation::find_check(checks, "plume_air_entrainment");
  std::printf("plume in air: db/dz %.3f, alpha %.3f (%.2f-%.2f), m %.3f, virtual origin %.2f m\n", r.spreading_rate,
              r.alpha, band.low, band.high, r.velocity_exponent, r.origin);
  EXPECT_GE(r.alpha, band.low);
  EXPECT_LE(r.alpha, band.high);
  // The window, as validation::plume fits it: five source diameters above
  // the source to 80 % of the domain's height.
  const double source = s->emitters.at(0).shape.center.y, diameter = 2 * s->emitters.at(0).shape.radius;
  const double top = s->domain.min.y + 0.8 * (s->domain.max.y - s->domain.min.y) - source;
  int slabs = 0;
  for (const auto& row : r.profile.rows) {
    if (row[0] < 5 * diameter || row[0] > top) continue;
    ++slabs;
    EXPECT_GT(row[3], 0.0) << "centreline speed at " << row[0] << " m above the source";
  }
  EXPECT_GE(slabs, 4);
}

TEST(Validation, AHotSourceMakesAPlumeThatWidensWithHeight) {
  const auto r = validation::plume(validation_scene("plume.json"), 5.0, 3.0);
  std::printf("plume: db/dz %.3f, alpha %.3f, virtual origin %.2f m (Morton, Taylor & Turner: 0.12)\n",
              r.spreading_rate, r.alpha, r.origin);
  EXPECT_GT(r.spreading_rate, 0.0);
}

TEST(Validation, AThermalGrowsAsItRises) {
  const auto r = validation::thermal(validation_scene("thermal.json"), 1.2);
  std::printf("thermal: r/z %.3f, z ~ t^%.2f\n", r.radius_over_height, r.height_exponent);
  ASSERT_GT(r.path.rows.size(), 10u);
  EXPECT_GT(r.path.rows.back()[1], r.path.rows.front()[1] + 0.5);  // it rises
  EXPECT_GT(r.radius_over_height, 0.0);                            // and widens as it does
}

}  // namespace
}  // namespace wisp
