// Collider materials: roughness holds a spreading flow back, walls exchange
// heat by Newton's law, deposition and filtering move aerosol mass without
// losing any, and a porous wall passes its porosity.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using nlohmann::json;

constexpr double kAirHeatCapacity = 1005.0;  // J/(kg K), the c_p the contact layer uses

World world_of(const json& scene) { return World(test::scene_from(scene.dump())); }

// One particle's attributes by name.
struct Reader {
  const Particles& P;
  float f(const char* name, std::size_t i) const { return P.f32(P.find(name))[i]; }
  Vec3 x(std::size_t i) const {
    const auto& c = P.core();
    return {P.f32(c.x)[i], P.f32(c.y)[i], P.f32(c.z)[i]};
  }
  Vec3 v(std::size_t i) const {
    const auto& c = P.core();
    return {P.f32(c.vx)[i], P.f32(c.vy)[i], P.f32(c.vz)[i]};
  }
  // kg of aerosol particle i carries (composition "smoke").
  double aerosol(std::size_t i) const { return double(f("mass", i)) * f("aerosol_smoke", i); }
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

// ---------------------------------------------------------------------------
// Roughness

// A hot jet rises 0.5 m and spreads under a wide plate whose underside is at
// y = 0.58; returns the 90th percentile of the distance from the axis of the
// smoke in the two spacings under it, after `seconds`.
double spread_under_plate(const std::string& material, double seconds, std::size_t& count) {
  json scene = json::parse(R"({
    "domain": {"min": [-0.8, 0, -0.8], "max": [0.8, 0.8, 0.8], "boundary": "open"},
    "solver": {"particle_spacing": 0.02, "turbulence": {"amplitude": 0}},
    "emitters": [{"shape": {"type": "disc", "center": [0, 0.05, 0], "radius": 0.05, "normal": [0, 1, 0]},
                  "rate": 2000, "velocity": [0, 1.5, 0], "temperature": 450, "lifetime": 20}],
    "colliders": [{"shape": {"type": "box", "center": [0, 0.6, 0], "size": [1.4, 0.04, 1.4]}}]
  })");
  scene["colliders"][0]["material"] = material;
  World w = world_of(scene);
  EXPECT_FALSE(w.advance_to(seconds));
  const Reader r{w.particles()};
  std::vector<double> radius;
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    const Vec3 x = r.x(i);
    if (x.y > 0.58f - 2 * 0.02f && x.y < 0.58f) radius.push_back(std::hypot(x.x, x.z));
  }
  count = radius.size();
  return percentile(radius, 0.9);
}

TEST(Materials, RoughPlateHoldsASpreadingPlumeBack) {
  std::size_t smooth_n = 0, rough_n = 0;
  const double smooth = spread_under_plate("glass", 1.0, smooth_n);
  const double rough = spread_under_plate("concrete", 1.0, rough_n);
  std::printf("spread under the plate (90th percentile radius): glass %.3f m (%zu particles), concrete %.3f m (%zu); "
              "factor %.2f\n",
              smooth, smooth_n, rough, rough_n, smooth / rough);
  ASSERT_GT(smooth_n, 200u);
  ASSERT_GT(rough_n, 200u);
  EXPECT_GT(smooth / rough, 1.2);
}

}  // namespace
}  // namespace wisp
