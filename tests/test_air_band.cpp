// A band of air round the smoke (ambient.air_band, sim/air_band.h): the
// loader's refusals, the band trimmed from the fill and as full as the fill
// within it, a warm bubble rising as in a full fill, the band going round a
// plate instead of through it, and a
// resumed run going on bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using Json = nlohmann::json;
using test::scene_from;

// A closed box of still air, 0.4 m a side at 2 cm spacing, with a bubble of
// smoke at its middle (0.05 m radius, `kelvin`); the kernel's support is 6 cm.
Json bubble_box(double kelvin, double band) {
  Json j = Json::parse(R"({
    "domain": {"min": [0, 0, 0], "max": [0.4, 0.4, 0.4], "boundary": "closed"},
    "ambient": {"air": true, "temperature": 293.15},
    "solver": {"particle_spacing": 0.02, "viscosity": 0.0, "cooling_rate": 0, "thermal_diffusivity": 0,
               "vorticity_confinement": 0, "turbulence": {"amplitude": 0}, "time_step": {"max": 0.004}},
    "compositions": {"smoke": {"color": [0.8, 0.8, 0.8], "species": {"air": 1}, "aerosol": {"loading": 0.005}}},
    "emitters": [{"composition": "smoke", "mode": "burst", "lifetime": 100,
                  "shape": {"type": "sphere", "center": [0.2, 0.15, 0.2], "radius": 0.05}}]
  })");
  j["emitters"][0]["temperature"] = kelvin;
  if (band > 0) j["ambient"]["air_band"] = band;
  return j;
}

using test::pointer_of;

Error error_of(const Json& scene) { return test::rejection_of(scene.dump()); }

struct Split {
  std::vector<Vec3> smoke, air;
};
Split split(const World& w) {
  const Particles& P = w.particles();
  const auto& c = P.core();
  const int air = w.scene().air_composition();
  Split s;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 x{P.f32(c.x)[i], P.f32(c.y)[i], P.f32(c.z)[i]};
    (P.u8(c.composition)[i] == air ? s.air : s.smoke).push_back(x);
  }
  return s;
}

double distance_to(const std::vector<Vec3>& points, Vec3 x) {
  double d = 1e30;
  for (const Vec3& p : points) d = std::min(d, static_cast<double>(length(p - x)));
  return d;
}

TEST(AirBandLoad, RefusesABandWhereItCannotStand) {
  struct Case {
    const char* what;
    std::function<void(Json&)> edit;
    const char* pointer;
    const char* says;
  };
  const std::vector<Case> cases = {
      {"without air mode", [](Json& j) { j["ambient"]["air"] = false; }, "/ambient/air_band", "only in air mode"},
      {"thinner than the kernel", [](Json& j) { j["ambient"]["air_band"] = 0.03; }, "/ambient/air_band", "support"},
      {"negative", [](Json& j) { j["ambient"]["air_band"] = -0.1; }, "/ambient/air_band", ""},
      {"with wind from an inflow",
       [](Json& j) {
         j["domain"]["faces"] = {{"x_min", {{"type", "inflow"}, {"velocity", {0.5, 0, 0}}}}, {"x_max", "outflow"}};
       },
       "/ambient/air_band", "inflow"},
      {"with a moving collider",
       [](Json& j) {
         j["colliders"] = Json::parse(R"([{"shape": {"type": "box", "center": [0.1, 0.3, 0.1], "size": [0.05, 0.05,
             0.05]}, "motion": {"velocity": [0.1, 0, 0]}}])");
       },
       "/ambient/air_band", "moves"},
  };
  for (const Case& c : cases) {
    Json j = bubble_box(350, 0.1);
    c.edit(j);
    const Error e = error_of(j);
    EXPECT_EQ(pointer_of(e), c.pointer) << c.what << ": " << e.message;
    EXPECT_NE(e.message.find(c.says), std::string::npos) << c.what << ": " << e.message;
    EXPECT_EQ(e.message.find('\n'), std::string::npos) << c.what;
  }
  EXPECT_TRUE(parse_scene(bubble_box(350, 0.1).dump())) << "the band itself is accepted";
}

// The band keeps the fill's own lattice within it, so the air there is the
// full fill's point for point, and nothing beyond the buffer and its one
// spacing of slack (its points' cells reach half a diagonal past them).
TEST(AirBand, KeepsTheFillsAirWithinTheBandAndNoneFarBeyond) {
  const double band = 0.08, support = 0.06, spacing = 0.02;
  auto scene = [&](double b) {
    Json j = bubble_box(350, b);
    j["domain"]["max"] = {0.6, 0.6, 0.6};
    return test::compiled(scene_from(j.dump()));
  };
  World full(scene(0));
  World trimmed(scene(band));
  const Split f = split(full), t = split(trimmed);
  ASSERT_EQ(t.smoke.size(), f.smoke.size());
  std::size_t full_near = 0, trimmed_near = 0;
  double farthest = 0;
  for (const Vec3& x : f.air) full_near += distance_to(f.smoke, x) < band - spacing ? 1 : 0;
  for (const Vec3& x : t.air) {
    const double d = distance_to(t.smoke, x);
    trimmed_near += d < band - spacing ? 1 : 0;
    farthest = std::max(farthest, d);
  }
  std::printf("band of %.2f m: %zu air particles of the fill's %zu; within the band %zu (fill %zu); farthest %.3f m\n",
              band, t.air.size(), f.air.size(), trimmed_near, full_near, farthest);
  EXPECT_EQ(trimmed_near, full_near);
  EXPECT_LT(farthest, band + support + spacing * (1.0 + std::sqrt(3.0)));
  EXPECT_LT(t.air.size(), f.air.size() / 3);
}

Vec3 smoke_centroid(const World& w) {
  const Split s = split(w);
  Vec3 sum{0, 0, 0};
  for (const Vec3& p : s.smoke) sum = sum + p;
  return sum * (1.0f / static_cast<float>(s.smoke.size()));
}

// A warm bubble rises through a band of air as through the full fill of a
// domain open on every side: what the band leaves out is still air far off.
// Tolerance 5 % of the rise. The reference is open because a closed box's
// walls hold back the air the bubble pushes aside (0.2 m from it here, the
// closed fill's bubble rose 0.0866 m in 0.3 s, the open fill's 0.0947 m),
// which the band's open edge does not.
TEST(AirBand, AWarmBubbleRisesAsInTheFullFillOfAnOpenDomain) {
  auto rise = [](double band) {
    Json j = bubble_box(400, band);
    j["domain"]["max"] = {0.5, 0.6, 0.5};
    j["domain"]["boundary"] = band > 0 ? "closed" : "open";
    j["emitters"][0]["shape"]["center"] = {0.25, 0.15, 0.25};
    World w(test::compiled(scene_from(j.dump())));
    const Vec3 start = smoke_centroid(w);
    EXPECT_FALSE(w.advance_to(0.3));
    return std::pair<double, std::size_t>(smoke_centroid(w).y - start.y, w.particles().size());
  };
  const auto [full, full_n] = rise(0);
  const auto [narrow, narrow_n] = rise(0.07);
  const auto [wide, wide_n] = rise(0.14);
  std::printf("warm bubble's rise in 0.3 s: %.4f m in the open fill (%zu particles), %.4f m in a band of 0.07 m (%zu), "
              "%.4f m in 0.14 m (%zu)\n", full, full_n, narrow, narrow_n, wide, wide_n);
  ASSERT_GT(full, 0.02);
  EXPECT_NEAR(narrow, full, 0.05 * full);
  EXPECT_NEAR(wide, full, 0.05 * full);
  EXPECT_LT(narrow_n, full_n / 3);
}

// Air beyond a plate is not near the smoke under it: the band reaches it
// only round the plate's edges.
TEST(AirBand, GoesRoundAPlateNotThroughIt) {
  Json j = bubble_box(350, 0.08);
  j["domain"]["max"] = {0.6, 0.6, 0.6};
  j["emitters"][0]["shape"]["center"] = {0.3, 0.25, 0.3};
  j["colliders"] = Json::parse(R"([{"shape": {"type": "box", "center": [0.3, 0.34, 0.3], "size": [0.4, 0.02, 0.4]}}])");
  World w(test::compiled(scene_from(j.dump())));
  const Split s = split(w);
  std::size_t over = 0, under = 0;
  for (const Vec3& x : s.air) {
    const bool middle = std::abs(x.x - 0.3f) < 0.1f && std::abs(x.z - 0.3f) < 0.1f;
    if (middle && x.y > 0.35f) ++over;
    if (middle && x.y < 0.33f && x.y > 0.3f) ++under;
  }
  std::printf("air over the plate's middle: %zu particles; under it: %zu\n", over, under);
  EXPECT_GT(under, 0u);
  EXPECT_EQ(over, 0u) << "straight through the plate, the air 1-2 spacings over it is within the band";
}

// What is in the band follows from the particles alone: a world restored
// from another's state steps on as that one does, bit for bit.
TEST(AirBand, AResumedWorldGoesOnBitForBit) {
  const auto scene = test::compiled(scene_from(bubble_box(400, 0.08).dump()));
  World a(scene);
  ASSERT_FALSE(a.advance_to(0.1));
  World b(scene);
  ASSERT_FALSE(b.load_state(a.save_state()));
  ASSERT_FALSE(a.advance_to(0.2));
  ASSERT_FALSE(b.advance_to(0.2));
  EXPECT_GT(a.particles().size(), 0u);
  EXPECT_TRUE(a.save_state() == b.save_state());
}

}  // namespace
}  // namespace wisp
