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

// The gas a particle stands for, from physics rather than from the simulation:
// c_p of air at 300 K (Incropera & DeWitt, Table A.4) and the ideal-gas
// density p M / (R T) at 1 atm.
constexpr double kAirHeatCapacity = 1007.0;  // J/(kg K)
double air_density(double temperature) { return 101325.0 * 0.028965 / (8.314462618 * temperature); }

// T_w + (T0 - T_w) exp(-k t): Newton cooling of the gas a particle of edge s
// stands for through the wall area s^2 it covers, k = h s^2 / (rho s^3 c_p),
// with the density of the gas at its starting temperature (its mass is fixed).
double newton_cooling(double t0, double t_wall, double h, double spacing, double seconds) {
  const double k = h / (air_density(t0) * kAirHeatCapacity * spacing);
  return t_wall + (t0 - t_wall) * std::exp(-k * seconds);
}

World world_of(const json& scene) { return World(test::compiled(test::scene_from(scene.dump()))); }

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

// A hot jet rises 0.5 m and spreads under a wide plate (underside at y =
// 0.58) of the material keys `material`; returns the 90th percentile of the
// distance from the axis of the smoke in the two spacings under it after
// `seconds`, and in `count` how many particles that is.
double spread_under_plate(const json& material, double seconds, std::size_t& count) {
  json scene = json::parse(R"({
    "domain": {"min": [-0.8, 0, -0.8], "max": [0.8, 0.8, 0.8], "boundary": "open"},
    "solver": {"particle_spacing": 0.02, "turbulence": {"amplitude": 0}},
    "emitters": [{"shape": {"type": "disc", "center": [0, 0.05, 0], "radius": 0.05, "normal": [0, 1, 0]},
                  "rate": 2000, "velocity": [0, 1.5, 0], "temperature": 450, "lifetime": 20}],
    "colliders": [{"shape": {"type": "box", "center": [0, 0.6, 0], "size": [1.4, 0.04, 1.4]}}]
  })");
  scene["colliders"][0].update(material);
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
  // The same jet under glass (slip), concrete (friction and roughness 1) and
  // a plate with roughness alone, so that the contact-layer skin friction is
  // seen to do the holding back, not only the friction on impact. Measured:
  // glass spreads 1.97 times as far as concrete and 1.86 times as far as
  // roughness alone (1.7 and 2.3 times concrete at 0.7 s and 1.3 s).
  std::size_t smooth_n = 0, rough_n = 0, skin_n = 0;
  const double smooth = spread_under_plate({{"material", "glass"}}, 1.0, smooth_n);
  const double rough = spread_under_plate({{"material", "concrete"}}, 1.0, rough_n);
  const double skin = spread_under_plate({{"material", "smooth"}, {"roughness", 1.0}}, 1.0, skin_n);
  std::printf("spread under the plate after 1 s (90th percentile radius): glass %.3f m (%zu particles), concrete "
              "%.3f m (%zu), roughness alone %.3f m (%zu); glass / concrete %.2f, glass / roughness alone %.2f\n",
              smooth, smooth_n, rough, rough_n, skin, skin_n, smooth / rough, smooth / skin);
  ASSERT_GT(smooth_n, 200u);
  ASSERT_GT(rough_n, 200u);
  ASSERT_GT(skin_n, 200u);
  EXPECT_GT(smooth / rough, 1.5);
  EXPECT_GT(smooth / skin, 1.5);
}

// ---------------------------------------------------------------------------
// Heat transfer

// Lone particles at rest, each over a wall of its own, with nothing else that
// changes their temperature: no cooling toward ambient, no conduction, no
// motion (no gravity, turbulence or drag).
TEST(Materials, ColdWallCoolsSmokeTouchingIt) {
  constexpr double kSpacing = 0.02, kT0 = 400, kTwall = 250, kH = 5, kTime = 1.0;
  World w = world_of(json::parse(R"({
    "domain": {"min": [-0.8, -0.3, -0.2], "max": [0.8, 0.3, 0.2], "boundary": "open"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "cooling_rate": 0, "thermal_diffusivity": 0, "mixing_diffusivity": 0,
               "drag": 0, "vorticity_confinement": 0, "turbulence": {"amplitude": 0}},
    "compositions": {"air": {"cooling_rate": 0, "thermal_diffusivity": 0}},
    "emitters": [
      {"mode": "burst", "shape": {"type": "point", "center": [-0.6, 0.01, 0]}, "temperature": 400, "lifetime": 100},
      {"mode": "burst", "shape": {"type": "point", "center": [-0.3, 0.04, 0]}, "temperature": 400, "lifetime": 100},
      {"mode": "burst", "shape": {"type": "point", "center": [0.0, 0.01, 0]}, "temperature": 400, "lifetime": 100},
      {"mode": "burst", "shape": {"type": "point", "center": [0.3, 0.01, 0]}, "temperature": 293.15, "lifetime": 100},
      {"mode": "burst", "shape": {"type": "point", "center": [0.6, 0.01, 0]}, "temperature": 293.15, "lifetime": 100}
    ],
    "colliders": [
      {"shape": {"type": "box", "center": [-0.45, -0.1, 0], "size": [0.5, 0.2, 0.2]}, "material": "smooth",
       "temperature": 250, "heat_transfer": 5},
      {"shape": {"type": "box", "center": [0.0, -0.1, 0], "size": [0.2, 0.2, 0.2]}, "material": "smooth",
       "temperature": 250, "heat_transfer": 0},
      {"shape": {"type": "box", "center": [0.3, -0.1, 0], "size": [0.2, 0.2, 0.2]}, "material": "hot_plate"},
      {"shape": {"type": "box", "center": [0.6, -0.1, 0], "size": [0.2, 0.2, 0.2]}, "material": "ice"}
    ]
  })"));
  ASSERT_EQ(w.particles().size(), 5u);
  ASSERT_FALSE(w.advance_to(kTime));
  const Reader r{w.particles()};
  // By where it started: the particles do not move.
  auto at = [&](double x0) {
    for (std::size_t i = 0; i < w.particles().size(); ++i) {
      if (std::abs(r.x(i).x - x0) < 0.05) return i;
    }
    ADD_FAILURE() << "no particle near x = " << x0;
    return std::size_t{0};
  };
  auto newton = [&](std::size_t, double t0, double t_wall, double h) {
    return newton_cooling(t0, t_wall, h, kSpacing, kTime);
  };
  const std::size_t cold = at(-0.6), far = at(-0.3), insulated = at(0.0), hot_plate = at(0.3), ice = at(0.6);
  for (std::size_t i : {cold, far, insulated, hot_plate, ice}) {
    EXPECT_LT(length(r.v(i)), 1e-4f) << "particle " << i << " should stay at rest";
  }
  const double cold_T = r.f("temperature", cold), cold_expected = newton(cold, kT0, kTwall, kH);
  std::printf("cold wall: %.3f K after %.1f s, Newton's law %.3f K (gas density %.4f kg/m3); hot plate %.2f K, "
              "ice %.2f K\n",
              cold_T, kTime, cold_expected, air_density(kT0), double(r.f("temperature", hot_plate)),
              double(r.f("temperature", ice)));
  // Within 1% of the temperature difference that is left, a stricter test than 1% of T.
  EXPECT_NEAR(cold_T - kTwall, cold_expected - kTwall, 0.01 * (cold_expected - kTwall));
  EXPECT_LT(cold_expected, kT0 - 20) << "the test should cool the particle measurably";
  EXPECT_FLOAT_EQ(r.f("temperature", far), float(kT0)) << "two spacings from the wall is outside the contact layer";
  EXPECT_FLOAT_EQ(r.f("temperature", insulated), float(kT0)) << "an insulated wall exchanges no heat";
  // The presets: a hot plate at 573.15 K, h = 25; ice at 263.15 K, h = 15.
  const double ambient = 293.15;
  EXPECT_GT(r.f("temperature", hot_plate), ambient + 5);
  EXPECT_NEAR(r.f("temperature", hot_plate), newton(hot_plate, ambient, 573.15, 25), 0.01 * (573.15 - ambient));
  EXPECT_LT(r.f("temperature", ice), ambient - 1);
  EXPECT_NEAR(r.f("temperature", ice), newton(ice, ambient, 263.15, 15), 0.01 * (ambient - 263.15));
}

// A whole layer of hot gas on a cold plate, without conduction between the
// particles: each cools as the gas it stands for does, whatever its SPH
// density (low at the layer's free top and beside the wall) says.
TEST(Materials, ColdWallCoolsALayerAtTheGasHeatCapacity) {
  constexpr double kSpacing = 0.02, kT0 = 400, kTwall = 250, kH = 5, kTime = 1.0;
  World w = world_of(json::parse(R"({
    "domain": {"min": [-0.4, -0.3, -0.4], "max": [0.4, 0.3, 0.4], "boundary": "open"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "cooling_rate": 0, "thermal_diffusivity": 0, "mixing_diffusivity": 0,
               "drag": 0, "vorticity_confinement": 0, "turbulence": {"amplitude": 0}, "stiffness": 1e-6},
    "compositions": {"air": {"cooling_rate": 0, "thermal_diffusivity": 0}},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0, 0.01, 0], "size": [0.3, 0.02, 0.3]},
                  "temperature": 400, "lifetime": 100}],
    "colliders": [{"shape": {"type": "box", "center": [0, -0.1, 0], "size": [0.6, 0.2, 0.6]}, "material": "smooth",
                   "temperature": 250, "heat_transfer": 5}]
  })"));
  ASSERT_GT(w.particles().size(), 100u);
  ASSERT_FALSE(w.advance_to(kTime));
  const Reader r{w.particles()};
  const double expected = newton_cooling(kT0, kTwall, kH, kSpacing, kTime);
  double worst = 0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    const double dT = r.f("temperature", i) - kTwall;
    worst = std::max(worst, std::abs(dT / (expected - kTwall) - 1));
  }
  std::printf("cold wall under a layer: every particle within %.3g%% of Newton's law (%.3f K)\n", 100 * worst,
              expected);
  EXPECT_LT(worst, 0.01);
}

// ---------------------------------------------------------------------------
// Deposition and filtering: aerosol moves, none is lost

// Wood smoke (no evaporation: its aerosol mass changes only by deposition)
// blown sideways against a depositing block in a closed box; nothing leaves
// and nothing retires. Measured: 2.4% of the aerosol deposited, the balance
// closing to 1e-6 of what was emitted.
TEST(Materials, DepositionConservesAerosolMass) {
  constexpr float kSpacing = 0.02f;
  World w = world_of(json::parse(R"({
    "domain": {"min": [-0.4, 0, -0.3], "max": [0.4, 0.6, 0.3], "boundary": "closed"},
    "solver": {"particle_spacing": 0.02, "turbulence": {"amplitude": 0.2, "scale": 0.1}},
    "compositions": {"smoke": {"preset": "wood_smoke", "lifetime": 100}},
    "emitters": [{"shape": {"type": "disc", "center": [-0.3, 0.2, 0], "radius": 0.05, "normal": [1, 0, 0]},
                  "rate": 1500, "velocity": [2, 0, 0], "temperature": 400, "stop": 1.0}],
    "colliders": [{"shape": {"type": "box", "center": [0.15, 0.25, 0], "size": [0.1, 0.4, 0.4]}, "material": "smooth",
                   "deposition": 0.5}]
  })"));
  ASSERT_EQ(w.scene().compositions[0].aerosol.evaporation_rate, 0.0f) << "the test needs an aerosol that does not evaporate";
  ASSERT_GT(w.scene().compositions[0].aerosol.loading, 0.0f);
  ASSERT_FALSE(w.advance_to(2.0));
  const AerosolBalance b = w.aerosol_balance();
  const double accounted = b.airborne + b.deposited + b.filtered + b.retired;
  std::printf("aerosol: emitted %.6g kg, airborne %.6g, deposited %.6g (%.2f%%), filtered %.3g, retired %.3g; "
              "residual %.2e of emitted\n",
              b.emitted, b.airborne, b.deposited, 100 * b.deposited / b.emitted, b.filtered, b.retired,
              (accounted - b.emitted) / b.emitted);
  ASSERT_GT(b.emitted, 0.0);
  EXPECT_NEAR(accounted, b.emitted, 0.005 * b.emitted);
  EXPECT_GT(b.deposited, 0.01 * b.emitted) << "the smoke should leave a substantial share on the wall";
  EXPECT_EQ(b.filtered, 0.0) << "the wall is not porous";
  // The airborne total is what the particles carry.
  const Reader r{w.particles()};
  double carried = 0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) carried += r.aerosol(i);
  EXPECT_NEAR(carried, b.airborne, 1e-6 * b.emitted);
  // The one collider holds all of it, and its deposition map sums to the same
  // mass, on its surface.
  const std::vector<ColliderTake> takes = w.collider_takes();
  ASSERT_EQ(takes.size(), 1u);
  EXPECT_DOUBLE_EQ(takes[0].deposited, b.deposited);
  const std::vector<DepositPoint> map = w.deposits(0);
  ASSERT_FALSE(map.empty());
  double mapped = 0;
  float farthest = 0;
  for (const DepositPoint& d : map) {
    mapped += d.mass;
    EXPECT_GT(d.mass, 0.0);
    const float distance = w.collider_distance(0, d.position);
    farthest = std::max(farthest, std::abs(distance));
    EXPECT_LE(std::abs(distance), kSpacing)
        << "a deposit at " << d.position.x << " " << d.position.y << " " << d.position.z << " is off the wall";
  }
  std::printf("deposition map: %zu bins, %.6g kg, the farthest %.4f m from the surface\n", map.size(), mapped,
              double(farthest));
  EXPECT_NEAR(mapped, takes[0].deposited, 1e-9 * b.emitted + 1e-6 * takes[0].deposited);
}

// A particle that reaches two depositing walls in the same step (in a corner)
// leaves aerosol on both, and each wall's take says what it got.
TEST(Materials, DepositionInACornerIsCreditedToBothWalls) {
  // One particle of soot, inside the contact margin (half a spacing) of a
  // floor and of a wall at once, moving into the corner at 1 m/s toward each:
  // in its first step both take the same share, 0.5 min(1, |v_n| dt / spacing).
  World w = world_of(json::parse(R"({
    "domain": {"min": [-0.3, -0.3, -0.3], "max": [0.3, 0.3, 0.3], "boundary": "open"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "drag": 0, "turbulence": {"amplitude": 0}},
    "compositions": {"smoke": {"preset": "soot", "lifetime": 100}},
    "emitters": [{"mode": "burst", "shape": {"type": "point", "center": [-0.005, 0.005, 0]}, "velocity": [1, -1, 0]}],
    "colliders": [
      {"shape": {"type": "box", "center": [0, -0.1, 0], "size": [0.4, 0.2, 0.4]}, "material": "smooth", "deposition": 0.5},
      {"shape": {"type": "box", "center": [0.1, 0.1, 0], "size": [0.2, 0.2, 0.4]}, "material": "smooth", "deposition": 0.5}
    ]
  })"));
  ASSERT_EQ(w.particles().size(), 1u);
  ASSERT_FALSE(w.advance_to(0.05));
  const AerosolBalance b = w.aerosol_balance();
  const std::vector<ColliderTake> takes = w.collider_takes();
  std::printf("corner: deposited %.4g kg of %.4g; the floor's take %.4g, the wall's %.4g\n", b.deposited, b.emitted,
              takes.at(0).deposited, takes.at(1).deposited);
  EXPECT_NEAR(b.airborne + b.deposited, b.emitted, 1e-5 * b.emitted);
  ASSERT_GT(b.deposited, 0.0);
  EXPECT_DOUBLE_EQ(takes[0].deposited + takes[1].deposited, b.deposited);
  EXPECT_NEAR(takes[1].deposited, takes[0].deposited, 0.05 * b.deposited) << "each wall should be credited with its share";
  EXPECT_FALSE(w.deposits(0).empty());
  EXPECT_FALSE(w.deposits(1).empty()) << "the wall's deposition map should hold its share";
}

// The deposition map is kept in the collider's own frame: the aerosol a
// moving plate took stays on it as it goes on.
TEST(Materials, DepositsMoveWithTheirCollider) {
  World w = world_of(json::parse(R"({
    "domain": {"min": [-0.6, 0, -0.4], "max": [0.8, 0.6, 0.4], "boundary": "open"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "turbulence": {"amplitude": 0}},
    "compositions": {"smoke": {"preset": "soot", "lifetime": 100}},
    "emitters": [{"shape": {"type": "disc", "center": [0, 0.1, 0], "radius": 0.05, "normal": [0, 1, 0]},
                  "rate": 1000, "velocity": [0, 2, 0], "stop": 0.3}],
    "colliders": [{"shape": {"type": "box", "center": [0, 0.3, 0], "size": [0.3, 0.04, 0.3]}, "material": "smooth",
                   "deposition": 0.5, "motion": {"velocity": [0.5, 0, 0]}}]
  })"));
  ASSERT_FALSE(w.advance_to(0.6));
  const std::vector<DepositPoint> map = w.deposits(0);
  ASSERT_FALSE(map.empty());
  double mass = 0, mean_x = 0;
  for (const DepositPoint& d : map) {
    mass += d.mass;
    mean_x += d.mass * d.position.x;
    EXPECT_LE(std::abs(w.collider_distance(0, d.position)), 0.02f) << "a deposit left behind at x = " << d.position.x;
  }
  mean_x /= mass;
  std::printf("moving plate: %zu bins, their centre at x = %.3f m, the plate's at 0.300 m\n", map.size(), mean_x);
  EXPECT_NEAR(mass, w.collider_takes()[0].deposited, 1e-6 * mass);
  EXPECT_GT(mean_x, 0.15) << "the deposits should have moved on with the plate";
}

// ---------------------------------------------------------------------------
// Porosity

struct Screen {
  std::size_t particles = 0, passed = 0;
  double passed_speed = 0;    // mean x speed of the passed particles, m/s
  double blocked_speed = 0;   // mean |v| of those held in front
  double passed_aerosol = 0;  // mean aerosol per passed particle, kg
  double blocked_aerosol = 0; // and per particle held in front
  AerosolBalance balance;
  ColliderTake take;
};

// A sheet of 45 x 45 particles one spacing thick, moving at 1 m/s toward a
// porous wall 0.04 m thick at x = 0.2 with nothing else acting on them (no
// gravity, drag, turbulence; a single layer is below the rest density, so
// the clamped pressure is zero). After 0.6 s every particle has reached it.
Screen through_screen(float porosity, float loss, float filtering) {
  json scene = json::parse(R"({
    "domain": {"min": [-0.2, -0.6, -0.6], "max": [1.0, 0.6, 0.6], "boundary": "open"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "drag": 0, "viscosity": 0, "vorticity_confinement": 0,
               "mixing_diffusivity": 0, "turbulence": {"amplitude": 0}},
    "compositions": {"smoke": {"preset": "soot", "lifetime": 100}},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0, 0, 0], "size": [0.02, 0.9, 0.9]},
                  "velocity": [1, 0, 0]}],
    "colliders": [{"shape": {"type": "box", "center": [0.2, 0, 0], "size": [0.04, 1.1, 1.1]}, "material": "smooth"}]
  })");
  json& c = scene["colliders"][0];
  c["porosity"] = porosity;
  c["pressure_loss"] = loss;
  c["filtering"] = filtering;
  World w = world_of(scene);
  Screen s;
  s.particles = w.particles().size();
  EXPECT_FALSE(w.advance_to(0.6));
  const Reader r{w.particles()};
  EXPECT_EQ(w.particles().size(), s.particles) << "no particle may leave";
  std::size_t blocked = 0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    if (r.x(i).x > 0.22f) {
      ++s.passed;
      s.passed_speed += r.v(i).x;
      s.passed_aerosol += r.aerosol(i);
    } else {
      EXPECT_LT(r.x(i).x, 0.18f) << "particle " << i << " is still in the wall";
      ++blocked;
      s.blocked_speed += length(r.v(i));
      s.blocked_aerosol += r.aerosol(i);
    }
  }
  if (s.passed) s.passed_speed /= double(s.passed), s.passed_aerosol /= double(s.passed);
  if (blocked) s.blocked_speed /= double(blocked), s.blocked_aerosol /= double(blocked);
  s.balance = w.aerosol_balance();
  s.take = w.collider_takes().at(0);
  return s;
}

TEST(Materials, PorousScreenPassesItsPorosity) {
  for (float p : {0.3f, 0.7f}) {
    SCOPED_TRACE(p);
    const Screen s = through_screen(p, 0.4f, 0.0f);
    const double n = double(s.particles), fraction = double(s.passed) / n;
    const double sigma = std::sqrt(p * (1 - p) / n);
    std::printf("porosity %.1f: %zu of %zu particles passed (%.4f, %.1f sigma off); passed at %.4f m/s, "
                "held at %.2g m/s\n",
                double(p), s.passed, s.particles, fraction, (fraction - p) / sigma, s.passed_speed, s.blocked_speed);
    ASSERT_GT(s.particles, 1900u);
    EXPECT_NEAR(fraction, p, 4 * sigma);
    // Relative to the wall (at rest) a passed particle keeps 1 - loss of its speed.
    EXPECT_NEAR(s.passed_speed, 0.6, 0.02);
    EXPECT_LT(s.blocked_speed, 0.05) << "a particle that finds the wall closed stops at it";
  }
}

TEST(Materials, PorousScreenFiltersWhatPassesIt) {
  const Screen s = through_screen(0.5f, 0.4f, 0.5f);
  std::printf("filtering 0.5: passed particles carry %.4g kg of aerosol, held ones %.4g (ratio %.4f); "
              "filtered %.4g kg, %.4g expected\n",
              s.passed_aerosol, s.blocked_aerosol, s.passed_aerosol / s.blocked_aerosol, s.take.filtered,
              double(s.passed) * 0.5 * s.blocked_aerosol);
  ASSERT_GT(s.passed, 500u);
  EXPECT_NEAR(s.passed_aerosol / s.blocked_aerosol, 0.5, 0.005);
  // Every passed particle left the other half in the wall.
  EXPECT_NEAR(s.take.filtered, double(s.passed) * 0.5 * s.blocked_aerosol, 0.005 * s.take.filtered);
  EXPECT_DOUBLE_EQ(s.balance.filtered, s.take.filtered);
  EXPECT_EQ(s.take.deposited, 0.0);
  EXPECT_NEAR(s.balance.airborne + s.balance.filtered, s.balance.emitted, 1e-4 * s.balance.emitted);
}

}  // namespace
}  // namespace wisp
