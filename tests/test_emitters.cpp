// Emitters: continuous rate and lifetime give the expected counts; bursts fill
// their shape at the particle spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "sim/emitter_shapes.h"
#include "support.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using test::scene_from;

std::string quiet_solver() {
  // No forces that matter: the test counts particles, it does not move them far.
  return R"("solver": {"particle_spacing": 0.05, "drag": 0, "turbulence": {"amplitude": 0},
             "vorticity_confinement": 0, "time_step": {"fixed": 0.001}},
    "ambient": {"gravity": [0, 0, 0]},
    "domain": {"min": [-10, -10, -10], "max": [10, 10, 10]})";
}

TEST(Emitters, ContinuousRateAndLifetimeGiveExpectedCounts) {
  World w(test::compiled(scene_from(R"({)" + quiet_solver() + R"(,
    "emitters": [{"shape": {"type": "sphere", "center": [0, 0, 0], "radius": 2},
                  "rate": 1000, "lifetime": 0.5, "start": 0.2, "stop": 1.5}]})")));
  EXPECT_EQ(w.particles().size(), 0u);
  struct Check { double t; double expected; };
  // Alive = rate * |[max(start, t - lifetime), min(stop, t)]|.
  for (Check c : {Check{0.1, 0}, Check{0.45, 250}, Check{0.7, 500}, Check{1.2, 500}, Check{1.6, 400},
                  Check{1.9, 100}, Check{2.1, 0}}) {
    ASSERT_FALSE(w.advance_to(c.t));
    // Steps of 1 ms: a particle retires in the step its age reaches the lifetime.
    EXPECT_NEAR(static_cast<double>(w.particles().size()), c.expected, 2.0) << "t = " << c.t;
  }
}

TEST(Emitters, FractionalRatesCarryOverExactly) {
  // 333.3 particles per second over 3 s with 1 ms steps (0.3333 per step).
  World w(test::compiled(scene_from(R"({)" + quiet_solver() + R"(,
    "emitters": [{"shape": {"type": "point"}, "rate": 333.3, "lifetime": 100, "position_jitter": 0.5}]})")));
  ASSERT_FALSE(w.advance_to(3.0));
  EXPECT_NEAR(static_cast<double>(w.particles().size()), 999.9, 1.0);
}

TEST(Emitters, IdsAreUniqueAndStable) {
  World w(test::compiled(scene_from(R"({)" + quiet_solver() + R"(,
    "emitters": [{"shape": {"type": "box", "center": [0, 0, 0], "size": [1, 1, 1]}, "rate": 2000, "lifetime": 0.3}]})")));
  ASSERT_FALSE(w.advance_to(0.6));
  const auto& P = w.particles();
  std::set<uint32_t> ids(P.u32(P.core().id).begin(), P.u32(P.core().id).end());
  EXPECT_EQ(ids.size(), P.size());
  // Older ids retired: what is left are the most recent ones.
  EXPECT_GT(*ids.begin(), 500u);
}

TEST(Emitters, BurstFillsABoxAtTheSpacing) {
  World w(test::compiled(scene_from(R"({)" + quiet_solver() + R"(,
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [1, 2, 3], "size": [0.5, 0.3, 0.2]}}]})")));
  const auto& P = w.particles();
  const auto& c = P.core();
  ASSERT_EQ(P.size(), 10u * 6u * 4u);
  // Every particle's nearest neighbour is one spacing away, and the lattice is centred on the box.
  double cx = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    cx += P.f32(c.x)[i];
    float nearest = 1e9f;
    for (std::size_t j = 0; j < P.size(); ++j) {
      if (i == j) continue;
      const float dx = P.f32(c.x)[i] - P.f32(c.x)[j], dy = P.f32(c.y)[i] - P.f32(c.y)[j],
                  dz = P.f32(c.z)[i] - P.f32(c.z)[j];
      nearest = std::min(nearest, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    EXPECT_NEAR(nearest, 0.05f, 1e-5f);
  }
  EXPECT_NEAR(cx / static_cast<double>(P.size()), 1.0, 1e-5);
}

TEST(Emitters, BurstFillsASphereWithItsVolume) {
  std::vector<Vec3> pts;
  ShapeDef s;
  s.type = ShapeType::sphere;
  s.radius = 0.3f;
  lattice_points(s, 0.02f, pts);
  const double expected = 4.0 / 3.0 * 3.14159265 * 0.3 * 0.3 * 0.3 / (0.02 * 0.02 * 0.02);
  EXPECT_NEAR(static_cast<double>(pts.size()), expected, 0.02 * expected);
  for (const Vec3& p : pts) EXPECT_LE(length(p), 0.3f * 1.0001f);
}

TEST(Emitters, BurstAtALaterStartFiresOnceThen) {
  World w(test::compiled(scene_from(R"({)" + quiet_solver() + R"(,
    "emitters": [{"mode": "burst", "start": 0.5, "lifetime": 10,
                  "shape": {"type": "disc", "center": [0, 0, 0], "radius": 0.2, "normal": [1, 1, 0]}}]})")));
  EXPECT_EQ(w.particles().size(), 0u);
  ASSERT_FALSE(w.advance_to(0.49));
  EXPECT_EQ(w.particles().size(), 0u);
  ASSERT_FALSE(w.advance_to(0.6));
  const std::size_t n = w.particles().size();
  // A disc of radius 0.2 at spacing 0.05: about pi r^2 / s^2 = 50 points, in one layer.
  EXPECT_NEAR(static_cast<double>(n), 3.14159 * 0.04 / 0.0025, 8.0);
  ASSERT_FALSE(w.advance_to(1.5));
  EXPECT_EQ(w.particles().size(), n);
}

TEST(Emitters, ContinuousEmissionIsInsideItsShapeWithItsVelocity) {
  World w(test::compiled(scene_from(R"({)" + quiet_solver() + R"(,
    "emitters": [{"shape": {"type": "disc", "center": [0, 1, 0], "radius": 0.3, "normal": [0, 1, 0]},
                  "rate": 5000, "velocity": [0, 2, 0], "velocity_jitter": 0.1, "temperature": 293.15}]})")));
  ASSERT_FALSE(w.step(0.002));
  const auto& P = w.particles();
  const auto& c = P.core();
  ASSERT_EQ(P.size(), 10u);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const float x = P.f32(c.x)[i], z = P.f32(c.z)[i];
    EXPECT_LE(std::sqrt(x * x + z * z), 0.3f + 1e-4f);
    EXPECT_NEAR(P.f32(c.vy)[i], 2.0f, 0.1f + 1e-3f);
  }
}

}  // namespace
}  // namespace wisp

namespace wisp {
namespace {

TEST(Emitters, LatticeCountAgreesWithTheLatticeItself) {
  // The count checks a scene before anything is allocated; it must be the
  // number of points a burst really makes.
  std::vector<Vec3> pts;
  for (ShapeType type : {ShapeType::point, ShapeType::box, ShapeType::sphere, ShapeType::disc}) {
    for (float size : {0.01f, 0.05f, 0.1f, 0.137f, 0.3f, 0.5f}) {
      ShapeDef s;
      s.type = type;
      s.radius = size;
      s.size = {size, 0.7f * size, 1.3f * size};
      s.normal = normalized(Vec3{0.2f, 1.0f, -0.4f});
      lattice_points(s, 0.02f, pts);
      EXPECT_EQ(lattice_count(s, 0.02f), static_cast<double>(pts.size())) << static_cast<int>(type) << " " << size;
    }
  }
  // Far too large to build: counted, not built.
  ShapeDef huge;
  huge.type = ShapeType::sphere;
  huge.radius = 1000.0f;
  EXPECT_NEAR(lattice_count(huge, 0.01f), 4.18879e15, 1e13);
}

}  // namespace
}  // namespace wisp

namespace wisp {
namespace {

TEST(ParticleLimit, EmissionStopsAtTheLimitWithOneWarningAndTheRunGoesOn) {
  World w(test::compiled(test::scene_from(R"({
    "domain": {"min": [-5, -5, -5], "max": [5, 5, 5]},
    "solver": {"particle_spacing": 0.05, "max_particles": 300, "turbulence": {"amplitude": 0}},
    "emitters": [{"rate": 1000, "lifetime": 100, "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 1}}]
  })")));
  ASSERT_FALSE(w.advance_to(0.2));
  EXPECT_EQ(w.particles().size(), 200u);
  EXPECT_TRUE(w.take_warnings().empty());
  ASSERT_FALSE(w.advance_to(1.0));
  EXPECT_EQ(w.particles().size(), 300u);
  const auto warned = w.take_warnings();
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NE(warned[0].find("solver.max_particles (300)"), std::string::npos) << warned[0];
  ASSERT_FALSE(w.advance_to(2.0));
  EXPECT_EQ(w.particles().size(), 300u);
  EXPECT_TRUE(w.take_warnings().empty());  // once
}

TEST(ParticleLimit, ParticlesThatEntrainAirStopSplittingAtTheLimit) {
  auto scene = load_scene_file(test::source_path("scenes/validation/plume.json"));
  ASSERT_TRUE(scene) << scene.error().text();
  scene->solver.max_particles = 1500;
  World w(test::compiled(*scene));
  std::size_t most = 0;
  for (int k = 1; k <= 40; ++k) {
    ASSERT_FALSE(w.advance_to(0.1 * k));
    most = std::max(most, w.particles().size());
  }
  EXPECT_EQ(most, 1500u);
  EXPECT_EQ(w.take_warnings().size(), 1u);
}

// Smoke that would start inside a solid is left out, with a warning that says
// how much: pushing a whole burst out at once would pile it on the surface and
// blow it apart.
TEST(EmitInsideSolids, ParticlesThatWouldStartInsideAColliderAreLeftOutWithAWarning) {
  const std::string burst = R"({
    "domain": {"min": [-1, -1, -1], "max": [1, 1, 1]},
    "solver": {"particle_spacing": 0.05, "turbulence": {"amplitude": 0}},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0, 0, 0], "size": [0.5, 0.5, 0.5]}}])";
  World alone(test::compiled(test::scene_from(burst + "}")));
  World w(test::compiled(test::scene_from(burst + R"(, "colliders": [{"shape": {"type": "sphere", "center": [0.25, 0, 0], "radius": 0.2}}]})")));
  const std::size_t all = alone.particles().size(), kept = w.particles().size();
  ASSERT_GT(all, kept);
  // The half of the sphere inside the box, (2/3) pi 0.2^3, at (0.05 m)^3 a particle: about 134.
  EXPECT_NEAR(static_cast<double>(all - kept), 2.0 / 3.0 * 3.14159265 * 0.008 / 1.25e-4, 15.0);
  const auto warned = w.take_warnings();
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NE(warned[0].find(fmt::format("/emitters/0: {} of the {} particles it fills its shape with lie inside "
                                       "collider 0 (/colliders/0) and were left out", all - kept, all)),
            std::string::npos)
      << warned[0];
  const Particles& P = w.particles();
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 p{P.f32(P.core().x)[i], P.f32(P.core().y)[i], P.f32(P.core().z)[i]};
    ASSERT_GE(length(p - Vec3{0.25f, 0, 0}), 0.2f);
  }
}

}  // namespace
}  // namespace wisp
