// Compositions: the ideal-gas density of every preset, buoyancy of a lone
// parcel, aerosol settling, conservation by mixing and evaporation, and the
// number-density formulation at an interface between light and heavy smoke.
// Expected values are computed here from the formulas of physics.md, not
// taken from the engine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "wisp/gas.h"
#include "support.h"
#include "validation/experiments.h"
#include "wisp/presets.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using nlohmann::json;
using test::scene_from;

constexpr double kR = 8.314462618, kMair = 0.028965, kP = 101325;

// 1 / sum_k Y_k / M_k of a preset's gas.
double molar_mass_of(const CompositionDef& c) {
  double inv = 0;
  for (const auto& f : c.species) inv += f.mass_fraction / find_gas_species(f.species)->molar_mass;
  return 1.0 / inv;
}

double parcel_density(const CompositionDef& c, double T) {
  return kP * molar_mass_of(c) / (kR * T) * (1.0 + c.aerosol.loading);
}

double air_density(double T) { return kP * kMair / (kR * T); }

// One particle of `preset` at temperature T, alone in a huge quiet domain.
json lone_parcel_scene(const std::string& preset, double T) {
  json s = json::parse(R"({
    "domain": {"min": [-100, -100, -100], "max": [100, 100, 100]},
    "ambient": {"temperature": 293.15},
    "solver": {"particle_spacing": 0.02},
    "emitters": [{"mode": "burst", "composition": "c", "shape": {"type": "point", "center": [0, 0, 0]}}]
  })");
  s["compositions"]["c"] = {{"preset", preset}};
  s["emitters"][0]["temperature"] = T;
  return s;
}

TEST(Compositions, EveryPresetHasTheIdealGasDensityAtEveryTemperature) {
  int checked = 0;
  for (const auto& p : composition_presets()) {
    for (double T : {200.0, 293.15, 373.15, 600.0, 1200.0}) {
      json s = lone_parcel_scene(p.name, T);
      // With rest_density the ambient air's density, a particle's density
      // at emission is its gas's: m = rho_p spacing^3.
      s["solver"]["rest_density"] = air_density(293.15);
      World w(test::compiled(scene_from(s.dump())));
      ASSERT_EQ(w.particles().size(), 1u);
      const double m = w.particles().f32(w.particles().find("mass"))[0];
      const double rho = m / std::pow(0.02, 3.0);
      const double expected = parcel_density(p.def, T);
      EXPECT_NEAR(rho / expected, 1.0, 1e-6) << p.name << " at " << T << " K";
      // The frame files' molar mass and loading are the preset's.
      EXPECT_NEAR(w.particles().f32(w.particles().find("molar_mass"))[0] / molar_mass_of(p.def), 1.0, 1e-6) << p.name;
      EXPECT_NEAR(w.particles().f32(w.particles().find("loading"))[0], p.def.aerosol.loading,
                  1e-6 * p.def.aerosol.loading)
          << p.name;
      ++checked;
    }
  }
  EXPECT_GE(checked, 8 * 5);
}

TEST(Compositions, ALoneParcelAcceleratesAtTheReducedGravityOfItsDensity) {
  struct Case {
    const char* preset;
    double T;
  };
  // Hot smoke rises, cold CO2 fog sinks, glycol fog near ambient barely moves.
  for (const Case c : {Case{"wood_smoke", 600}, Case{"dry_ice_fog", 260}, Case{"glycol_fog", 298},
                       Case{"steam", 373.15}, Case{"mushroom_burst", 1200}, Case{"candle_soot", 450}}) {
    const double a = validation::parcel_acceleration(c.preset, c.T);
    const CompositionDef& def = find_composition_preset(c.preset)->def;
    const double expected = -9.81 * (1.0 - air_density(293.15) / parcel_density(def, c.T));
    std::printf("%-15s at %6.1f K: a = %+.4f m/s^2, g (1 - rho_a / rho_p) = %+.4f m/s^2\n", c.preset, c.T, a,
                expected);
    EXPECT_NEAR(a, expected, 0.01 * std::abs(expected)) << c.preset;
  }
  // Direction: the fog sinks, the smoke rises.
  EXPECT_LT(validation::parcel_acceleration("dry_ice_fog", 260), -1.0);
  EXPECT_GT(validation::parcel_acceleration("wood_smoke", 600), 1.0);
}

TEST(Compositions, AnAerosolCloudSettlesAtTheStokesCunninghamSpeed) {
  for (double d : {1e-6, 10e-6, 50e-6}) {
    const double v = validation::cloud_fall_speed(d, 1000, 1.0), expected = validation::settling_theory(d, 1000);
    std::printf("d = %4.0f um: cloud falls at %.4g m/s, Stokes-Cunningham %.4g m/s (%+.2f%%)\n", d * 1e6, v, expected,
                100 * (v / expected - 1));
    EXPECT_NEAR(v / expected, 1.0, 0.02) << "d = " << d;
  }
}

TEST(Compositions, CoarseAshSettlesAtTheSchillerNaumannSpeed) {
  const double d = 200e-6, rho_s = 2000;
  const double stokes = (rho_s - air_density(293.15)) * 9.81 * d * d / (18 * 1.81e-5);
  const double expected = validation::settling_theory(d, rho_s);
  ASSERT_LT(expected, 0.5 * stokes);  // well past Re 1: the drag law matters
  const double v = validation::cloud_fall_speed(d, rho_s, 0.25);
  std::printf("d = 200 um ash: cloud falls at %.4g m/s, Schiller-Naumann %.4g m/s, Stokes %.4g m/s\n", v, expected,
              stokes);
  EXPECT_NEAR(v / expected, 1.0, 0.02);
}

// Fog on the left half of a closed box and smoke on the right, stirred by
// turbulence: the two mix.
json two_compositions_in_a_box(double evaporation) {
  json s = json::parse(R"({
    "domain": {"min": [0, 0, 0], "max": [0.3, 0.2, 0.2], "boundary": "closed"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "mixing_diffusivity": 0.002, "turbulence": {"amplitude": 2, "scale": 0.1}},
    "compositions": {
      "fog": {"preset": "dry_ice_fog", "entrainment": 0},
      "smoke": {"preset": "wood_smoke", "entrainment": 0}
    },
    "emitters": [
      {"mode": "burst", "composition": "fog", "shape": {"type": "box", "center": [0.075, 0.1, 0.1], "size": [0.15, 0.2, 0.2]}, "lifetime": 100},
      {"mode": "burst", "composition": "smoke", "shape": {"type": "box", "center": [0.225, 0.1, 0.1], "size": [0.15, 0.2, 0.2]}, "lifetime": 100}
    ]
  })");
  s["compositions"]["fog"]["aerosol"] = {{"evaporation_rate", evaporation}};
  return s;
}

TEST(Compositions, MixingConservesEverySpeciesAndAerosol) {
  World w(test::compiled(scene_from(two_compositions_in_a_box(0).dump())));
  const Particles& P = w.particles();
  const std::vector<std::string> names = {"Y_air", "Y_CO2", "Y_H2O", "aerosol_fog", "aerosol_smoke"};
  std::vector<double> before;
  for (const auto& n : names) before.push_back(test::total_of(P, n));
  const std::size_t count = P.size();
  ASSERT_FALSE(w.advance_to(1.0));
  ASSERT_EQ(P.size(), count);  // closed box: nothing leaves
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double after = test::total_of(P, names[k]);
    std::printf("%-14s %.9g -> %.9g kg, drift %.2g\n", names[k].c_str(), before[k], after,
                std::abs(after - before[k]) / before[k]);
    EXPECT_LT(std::abs(after - before[k]), 1e-6 * before[k]) << names[k];
  }
  // And the exchange did something: the smoke's particles now carry fog.
  const auto fog = P.f32(P.find("aerosol_fog"));
  const auto comp = P.u8(P.core().composition);
  double most = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (comp[i] == 1) most = std::max<double>(most, fog[i]);
  }
  const double fog_start = 5e-3 / (1 + 5e-3);
  EXPECT_GT(most, 0.05 * fog_start);
}

TEST(Compositions, GlycolDropletsEvaporateAtTheirRateAndConserveTheirSumWithTheVapour) {
  json s = two_compositions_in_a_box(0);
  s["compositions"]["fog"] = {{"preset", "glycol_fog"}, {"entrainment", 0}};
  const double rate = 0.5;
  s["compositions"]["fog"]["aerosol"] = {{"evaporation_rate", rate}};
  World w(test::compiled(scene_from(s.dump())));
  const Particles& P = w.particles();
  const double a0 = test::total_of(P, "aerosol_fog"), v0 = test::total_of(P, "Y_propylene_glycol");
  ASSERT_FALSE(w.advance_to(1.0));
  const double a1 = test::total_of(P, "aerosol_fog"), v1 = test::total_of(P, "Y_propylene_glycol");
  std::printf("glycol droplets %.6g -> %.6g kg (exp(-r t) predicts %.6g); vapour %.6g -> %.6g kg\n", a0, a1,
              a0 * std::exp(-rate), v0, v1);
  EXPECT_NEAR(a1 / a0, std::exp(-rate), 0.005);
  EXPECT_LT(std::abs((a1 + v1) - (a0 + v0)), 1e-6 * (a0 + v0));
}

// The mass fraction of water vapour in air at saturation, from the
// saturation pressure (which tests/test_gas.cpp holds to IAPWS-95).
double saturation_fraction(double T, double other_molar_mass) {
  const double x = water_saturation_pressure(static_cast<float>(T)) / kP, mv = 0.0180153;
  return x * mv / (x * mv + (1 - x) * other_molar_mass);
}

// One composition at rest in a closed box, without gravity, turbulence or cooling.
json water_box(const json& composition) {
  json s = json::parse(R"({
    "domain": {"min": [0, 0, 0], "max": [0.2, 0.2, 0.2], "boundary": "closed"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "turbulence": {"amplitude": 0}},
    "emitters": [{"mode": "burst", "composition": "c", "lifetime": 100,
                  "shape": {"type": "box", "center": [0.1, 0.1, 0.1], "size": [0.2, 0.2, 0.2]}}]
  })");
  s["compositions"]["c"] = composition;
  return s;
}

TEST(Compositions, SupersaturatedVapourCondensesToSaturation) {
  // Humid air at 290 K holding 5% water vapour, over three times what it can hold.
  World w(test::compiled(scene_from(water_box({{"species", {{"air", 0.95}, {"H2O", 0.05}}}, {"temperature", 290},
                                {"cooling_rate", 0},
                                {"aerosol", {{"diameter", 5e-6}, {"evaporation_rate", 2}}}}).dump())));
  const Particles& P = w.particles();
  const double total0 = test::total_of(P, "Y_H2O") + test::total_of(P, "aerosol_c");
  ASSERT_FALSE(w.advance_to(4.0));
  const double vapour = test::total_of(P, "Y_H2O"), droplets = test::total_of(P, "aerosol_c");
  double mass = 0;
  for (float m : P.f32(P.find("mass"))) mass += m;
  const double gas = 1 - droplets / mass;
  const double expected = saturation_fraction(290, kMair) * gas;
  std::printf("vapour %.5f of the mass (saturation %.5f), droplets %.5f\n", vapour / mass, expected, droplets / mass);
  EXPECT_NEAR(vapour / mass / expected, 1.0, 0.02);
  EXPECT_GT(droplets / mass, 0.03);
  // Each step's transfer is rounded twice in float (once in each fraction),
  // over 1000 steps: a few parts in a million.
  EXPECT_LT(std::abs(vapour + droplets - total0), 1e-5 * total0);
}

TEST(Compositions, FogDropletsEvaporateUntilTheColdGasIsSaturated) {
  World w(test::compiled(scene_from(water_box({{"preset", "dry_ice_fog"}, {"entrainment", 0}, {"cooling_rate", 0},
                                {"aerosol", {{"evaporation_rate", 2}}}}).dump())));
  const Particles& P = w.particles();
  const double droplets0 = test::total_of(P, "aerosol_c");
  ASSERT_FALSE(w.advance_to(4.0));
  const double vapour = test::total_of(P, "Y_H2O"), droplets = test::total_of(P, "aerosol_c");
  double mass = 0;
  for (float m : P.f32(P.find("mass"))) mass += m;
  // The gas other than water: CO2 and air half and half by mass.
  const double other = 1 / (0.5 / 0.0440095 + 0.5 / kMair);
  const double expected = saturation_fraction(260, other) * (1 - droplets / mass);
  std::printf("vapour %.6f of the mass (saturation %.6f); droplets %.6f -> %.6f\n", vapour / mass, expected,
              droplets0 / mass, droplets / mass);
  EXPECT_NEAR(vapour / mass / expected, 1.0, 0.02);
  EXPECT_GT(droplets, 0.5 * droplets0);  // cold gas holds little: most of the fog stays
  // Rounded as in the test above: each transfer twice in float, over 1000 steps.
  EXPECT_LT(std::abs(vapour + droplets - droplets0), 1e-5 * droplets0);
}

TEST(Compositions, PairForcesConserveMomentumBetweenParticlesOfDifferentMass) {
  json s = two_compositions_in_a_box(0);
  s["domain"] = {{"min", {-5, -5, -5}}, {"max", {5, 5, 5}}, {"boundary", "open"}};
  s["solver"]["turbulence"]["amplitude"] = 0;
  s["solver"]["drag"] = 0;
  s["solver"]["vorticity_confinement"] = 0;
  for (auto& e : s["emitters"]) {
    e["velocity_jitter"] = 0.5;
    e["position_jitter"] = 0.3;
  }
  World w(test::compiled(scene_from(s.dump())));
  const auto mass = w.particles().f32(w.particles().find("mass"));
  const auto [lo, hi] = std::minmax_element(mass.begin(), mass.end());
  ASSERT_GT(*hi / *lo, 2.0f);  // cold fog is over twice as heavy as hot smoke
  double abs0 = 0, abs1 = 0;
  const double p0 = test::total_momentum(w.particles(), abs0);
  for (int k = 0; k < 200; ++k) ASSERT_FALSE(w.step(0.001));
  const double p1 = test::total_momentum(w.particles(), abs1);
  std::printf("momentum: |P| %.3g -> %.3g kg m/s; sum |m v| %.3g\n", p0, p1, abs1);
  EXPECT_LT(std::abs(p1 - p0), 1e-5 * abs1);
}

TEST(Compositions, NumberDensityMakesNoFalseDensityAtAnInterface) {
  // A lattice at rest: heavy fog below y = 0.1, hot light smoke above. With
  // rho = m sum_j W_ij a smoke particle beside the fog would count the fog's
  // mass and read up to twice its rest density; with rho = m_i sum_j W_ij it
  // reads its own, the same as in its interior.
  json s = two_compositions_in_a_box(0);
  s["domain"] = {{"min", {-1, -1, -1}}, {"max", {1, 1, 1}}, {"boundary", "open"}};
  s["emitters"][0]["shape"] = {{"type", "box"}, {"center", {0, 0.0, 0}}, {"size", {0.2, 0.2, 0.2}}};
  s["emitters"][1]["shape"] = {{"type", "box"}, {"center", {0, 0.2, 0}}, {"size", {0.2, 0.2, 0.2}}};
  World w(test::compiled(scene_from(s.dump())));
  const Particles& P = w.particles();
  const auto y = P.f32(P.core().y), x = P.f32(P.core().x), z = P.f32(P.core().z);
  const auto rho = P.f32(P.core().density), m = P.f32(P.find("mass"));
  const double volume = std::pow(0.02, 3.0);
  double interface_ratio = 0, interior_ratio = 0;
  int at_interface = 0, inside = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (std::abs(x[i]) > 0.05 || std::abs(z[i]) > 0.05) continue;  // away from the side faces
    const double ratio = rho[i] * volume / m[i];                 // density over rest density
    if (std::abs(y[i] - 0.11) < 0.015) { interface_ratio += ratio; ++at_interface; }
    if (std::abs(y[i] - 0.21) < 0.015) { interior_ratio += ratio; ++inside; }
  }
  ASSERT_GT(at_interface, 0);
  ASSERT_GT(inside, 0);
  interface_ratio /= at_interface;
  interior_ratio /= inside;
  std::printf("smoke density / rest density: at the interface %.5f, inside %.5f\n", interface_ratio, interior_ratio);
  EXPECT_NEAR(interface_ratio / interior_ratio, 1.0, 1e-3);
}

}  // namespace
}  // namespace wisp
