// wisp validate's estimate: peak particles, time step, and warnings about
// scenes that are valid but probably not what their author meant.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "support.h"
#include "wisp/estimate.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using test::scene_from;

// The warnings other than "carries no aerosol", which every scene here
// without an aerosol.loading gets, and which its own test checks.
std::vector<std::string> other_warnings(const SceneEstimate& e) {
  std::vector<std::string> out;
  for (const auto& w : e.warnings) {
    if (w.find("carries no aerosol") == std::string::npos) out.push_back(w);
  }
  return out;
}

bool has_warning(const SceneEstimate& e, const std::string& part) {
  for (const auto& w : e.warnings) {
    if (w.find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(Estimate, PeakOfOverlappingEmittersMatchesASimulation) {
  // Continuous 1000/s for 0.5 s lifetimes (500 alive) plus a burst of 10 x 10 x 10
  // from t = 0.3 s for 1 s: the peak is 1500 between 0.5 s and 1.3 s.
  const SceneDef s = scene_from(R"({
    "domain": {"min": [-10, -10, -10], "max": [10, 10, 10]},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.05, "drag": 0, "turbulence": {"amplitude": 0}, "time_step": {"fixed": 0.001}},
    "emitters": [
      {"shape": {"type": "sphere", "radius": 3}, "rate": 1000, "lifetime": 0.5, "stop": 1.0},
      {"mode": "burst", "start": 0.3, "lifetime": 1.0, "shape": {"type": "box", "size": [0.5, 0.5, 0.5]}}
    ],
    "output": {"fps": 10, "frames": 20}
  })");
  const SceneEstimate e = estimate(s);
  EXPECT_EQ(e.peak_particles, 1500u);
  EXPECT_GE(e.peak_time, 0.3);
  EXPECT_LE(e.peak_time, 1.3);
  EXPECT_DOUBLE_EQ(e.duration, 2.0);
  EXPECT_NEAR(e.dt, 0.001, 1e-9);
  EXPECT_EQ(e.steps, 2000.0);
  EXPECT_TRUE(other_warnings(e).empty());

  // The simulated count never exceeds the estimate by more than one step's emission.
  World w(test::compiled(s));
  std::size_t most = 0;
  for (int f = 1; f <= 20; ++f) {
    ASSERT_FALSE(w.advance_to(f * 0.1));
    most = std::max(most, w.particles().size());
  }
  EXPECT_NEAR(static_cast<double>(most), 1500.0, 3.0);
  EXPECT_GT(e.memory_bytes, most * bytes_per_particle(s));
}

TEST(Estimate, ChargesAnAirModeParticleWhatTheWorldHoldsForIt) {
  // Air mode's dfsph solves keep each particle's neighbour list (about 100 at
  // ratio 1.5) and, with an open face, the coarse level's slots: most of what
  // it holds a particle. A memory guard that counted only the attributes and
  // the step's scratch would wave through a run three times its size.
  const SceneDef s = scene_from(R"({
    "domain": {"min": [0, 0, 0], "max": [0.3, 0.3, 0.3], "boundary": "closed", "faces": {"y_max": "outflow"}},
    "ambient": {"air": true},
    "solver": {"particle_spacing": 0.02, "turbulence": {"amplitude": 0}},
    "compositions": {"warm": {}},
    "emitters": [{"mode": "burst", "composition": "warm", "temperature": 330,
                  "shape": {"type": "sphere", "center": [0.15, 0.1, 0.15], "radius": 0.05}}],
    "output": {"fps": 50, "frames": 5}
  })");
  World w(test::compiled(s));
  ASSERT_FALSE(w.advance_to(0.1));
  const double held = static_cast<double>(w.memory_bytes()) / static_cast<double>(w.particles().size());
  // What estimate() charges a particle: its arrays, grown by doubling, and the lists with their room.
  const double charged =
      2.0 * static_cast<double>(bytes_per_particle(s)) + static_cast<double>(neighbour_list_bytes_per_particle(s));
  std::printf("air mode: the world holds %.0f B a particle, the estimate charges %.0f\n", held, charged);
  EXPECT_GE(charged, held);
  EXPECT_LE(charged, 2.5 * held);  // a bound, not a refusal of runs that fit
  EXPECT_EQ(neighbour_list_bytes_per_particle(scene_from(R"({"solver": {"particle_spacing": 0.02, "pressure_solver": "wcsph"}})")), 0u);
}

TEST(Estimate, AdaptiveStepFollowsTheSoundSpeedAndEmitterSpeed) {
  const SceneDef s = scene_from(R"({"solver": {"particle_spacing": 0.02, "stiffness": 100, "viscosity": 0,
      "thermal_diffusivity": 0, "time_step": {"max": 1, "cfl": 0.4}},
      "emitters": [{"velocity": [0, 5, 0], "velocity_jitter": 1}]})");
  // cfl h / (c + v) = 0.4 * 0.03 / (10 + 6)
  EXPECT_NEAR(estimate(s).dt, 0.4 * 0.03 / 16.0, 1e-9);
}

TEST(Estimate, WarnsAboutScenesThatDoNothingUseful) {
  EXPECT_TRUE(has_warning(estimate(scene_from(R"({"solver": {"particle_spacing": 0.02}})")), "/emitters: the scene has no emitters"));

  const SceneEstimate e = estimate(scene_from(R"({
    "domain": {"min": [0, 0, 0], "max": [1, 1, 1], "boundary": "open"},
    "solver": {"particle_spacing": 0.02},
    "emitters": [
      {"shape": {"type": "point", "center": [2, 0.5, 0.5]}, "rate": 10},
      {"shape": {"type": "point", "center": [0.5, 0.5, 0.5]}, "start": 99},
      {"shape": {"type": "point", "center": [0.5, 0.5, 0.5]}, "rate": 0},
      {"shape": {"type": "disc", "center": [0.5, 0.5, 0.5], "radius": 0.005}, "rate": 10}
    ],
    "output": {"fps": 10, "frames": 10}
  })"));
  ASSERT_EQ(other_warnings(e).size(), 4u);
  EXPECT_TRUE(has_warning(e, "/compositions/smoke/aerosol/loading: composition \"smoke\" carries no aerosol"));
  EXPECT_TRUE(has_warning(e, "/emitters/0/shape/center: (2, 0.5, 0.5) is outside the domain; its particles are removed"));
  EXPECT_TRUE(has_warning(e, "/emitters/1/start: 99 s is not before the end of the run (1 s)"));
  EXPECT_TRUE(has_warning(e, "/emitters/2: emits nothing (rate is 0)"));
  EXPECT_TRUE(has_warning(e, "/emitters/3/shape/radius: 0.005 m is under half the particle spacing"));
}

TEST(Estimate, WarningsReachTheCommandLineWithoutFailingIt) {
  const auto dir = test::temp_dir("estimate-cli");
  test::write_text(dir / "s.json", R"({"solver": {"particle_spacing": 0.05}, "output": {"frames": 2}})");
  const auto v = test::run_cli("validate " + (dir / "s.json").string());
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.err.find("wisp: warning: " + (dir / "s.json").string() + ": /emitters: the scene has no emitters"),
            std::string::npos) << v.err;
  const auto r = test::run_cli("run " + (dir / "s.json").string() + " --quiet --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("wisp: warning:"), std::string::npos) << r.err;
}

// A source that emits far more particles than its flow can carry off at the
// spacing piles them up, and the pressure then throws them apart (the random
// scenes that blew up all did this): the estimate says so, with the rate that would fit.
TEST(Estimate, WarnsOfAnEmitterThatPacksItsParticlesTooTightly) {
  auto with = [](const char* emitter) {
    return estimate(scene_from(std::string(R"({"domain": {"min": [0, 0, 0], "max": [1, 1, 1]},
      "solver": {"particle_spacing": 0.05}, "output": {"fps": 10, "frames": 10}, "emitters": [)") + emitter + "]}"));
  };
  // A point at 1.4 m/s carries off 1.4 / 0.05 = 28 spacings a second through one
  // spacing squared: 28 particles/s fit, 2800 are 100 times too many.
  const SceneEstimate crowded = with(R"({"shape": {"type": "point", "center": [0.5, 0.5, 0.5]}, "rate": 2800,
                                         "velocity": [0, 1.4, 0]})");
  ASSERT_TRUE(has_warning(crowded, "/emitters/0/rate: 2800 particles/s leaving at 1.4 m/s")) << crowded.warnings.size();
  EXPECT_TRUE(has_warning(crowded, "packs them 100 times tighter"));
  EXPECT_TRUE(has_warning(crowded, "lower the rate to about 28"));
  // A disc of radius 0.1 m at 1 m/s carries 0.0314 m^3/s, 251 particles of
  // (0.05 m)^3: sixteen times that is too many, and more than half a particle
  // per spacing squared in a 4 ms step.
  EXPECT_TRUE(other_warnings(with(R"({"shape": {"type": "disc", "center": [0.5, 0.5, 0.5], "radius": 0.1}, "rate": 3900,
                                     "velocity": [0, 1, 0]})")).empty());
  EXPECT_FALSE(other_warnings(with(R"({"shape": {"type": "disc", "center": [0.5, 0.5, 0.5], "radius": 0.1}, "rate": 4100,
                                      "velocity": [0, 1, 0]})")).empty());
  // A point at rest at 100 particles/s: the flow carries off too little, but
  // under half a particle arrives a step, so the pressure spreads them in time.
  EXPECT_TRUE(other_warnings(with(R"({"shape": {"type": "point", "center": [0.5, 0.5, 0.5]}, "rate": 100})")).empty());
}

// In air mode the air round a source must carry off at once what it adds,
// so the estimate speaks of a source that packs its particles twice as
// tightly as its flow carries them off, which smoke alone absorbs.
TEST(Estimate, WarnsOfAnEmitterThatPacksItsParticlesTwiceOverInAir) {
  using Json = nlohmann::json;
  auto with = [](bool air, int rate) {
    Json j = Json::parse(R"({"domain": {"min": [0, 0, 0], "max": [1, 1, 1], "boundary": "closed",
                                        "faces": {"y_max": "outflow"}},
      "solver": {"particle_spacing": 0.05, "time_step": {"max": 0.02}}, "output": {"fps": 10, "frames": 10},
      "emitters": [{"shape": {"type": "disc", "center": [0.5, 0.5, 0.5], "radius": 0.1}, "velocity": [0, 1, 0]}]})");
    j["ambient"]["air"] = air;
    j["emitters"][0]["rate"] = rate;
    return estimate(scene_from(j.dump()));
  };
  // The disc carries off 251 particles of (0.05 m)^3 a second at 1 m/s;
  // 540 are 2.15 times that, and 0.86 a spacing squared arrive in a 20 ms step.
  EXPECT_TRUE(other_warnings(with(true, 480)).empty());
  EXPECT_TRUE(has_warning(with(true, 540), "packs them 2 times tighter"));
  EXPECT_TRUE(other_warnings(with(false, 540)).empty());
}

// Two streams emitted into the same space against each other: the random
// scenes' seed 15 (a box and a sphere emitter crossing at 2.5 m/s, sound speed
// 4.47 m/s) threw particles to 46 m/s and, with other rounding, past 100 m/s.
TEST(Estimate, WarnsOfOverlappingEmittersWhoseStreamsMeetFast) {
  auto with = [](const char* second_velocity, const char* second_center) {
    return estimate(scene_from(std::string(R"({"domain": {"min": [0, 0, 0], "max": [1, 1, 1]},
      "solver": {"particle_spacing": 0.05}, "output": {"fps": 10, "frames": 10}, "emitters": [
      {"shape": {"type": "box", "center": [0.5, 0.5, 0.5], "size": [0.3, 0.3, 0.3]}, "rate": 200,
       "velocity": [-1.2, 0, 0]},
      {"shape": {"type": "sphere", "radius": 0.2, "center": )") + second_center + R"(}, "rate": 200, "velocity": )" +
                               second_velocity + "}]}"));
  };
  const SceneEstimate head_on = with("[1.2, 0, 0]", "[0.55, 0.5, 0.5]");
  EXPECT_TRUE(has_warning(head_on, "/emitters/0 and /emitters/1: their shapes overlap and their streams meet at 2.4 m/s"))
      << (head_on.warnings.empty() ? "no warning" : head_on.warnings.front());
  EXPECT_TRUE(has_warning(head_on, "tighter than the particle spacing"));
  // Together at one velocity, or apart, they do not meet.
  EXPECT_TRUE(other_warnings(with("[-1.2, 0, 0]", "[0.55, 0.5, 0.5]")).empty());
  EXPECT_TRUE(other_warnings(with("[1.2, 0, 0]", "[0.9, 0.9, 0.9]")).empty());
}

}  // namespace
}  // namespace wisp

// wisp validate --ranks N: each process's share of a run spread over N.
TEST(Estimate, SpreadOverProcessesSharesTheParticlesAndAddsGhostsThatGrowAsPartsShrink) {
  const wisp::SceneDef s = wisp::test::scene_from(R"({
    "solver": {"particle_spacing": 0.01},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0, 0.5, 0], "size": [1.0, 1.0, 1.0]}}],
    "output": {"frames": 2}
  })");
  const wisp::SceneEstimate e = wisp::estimate(s);
  ASSERT_GT(e.peak_particles, 100000u);
  const wisp::SpreadEstimate one = wisp::spread_estimate(s, e, 1);
  EXPECT_EQ(one.particles_per_rank, e.peak_particles);
  EXPECT_EQ(one.ghosts_per_rank, 0u);
  double last_fraction = 0;
  for (int n : {2, 8, 64}) {
    const wisp::SpreadEstimate r = wisp::spread_estimate(s, e, n);
    EXPECT_EQ(r.particles_per_rank, (e.peak_particles + n - 1) / n);
    // A cube of the share, grown by a support (a cell) on each side.
    const double side = std::cbrt(static_cast<double>(r.particles_per_rank)) * 0.01;
    const double expect = static_cast<double>(r.particles_per_rank) * (std::pow(1 + 2 * s.solver.support() / side, 3) - 1);
    EXPECT_NEAR(static_cast<double>(r.ghosts_per_rank), std::min(expect, static_cast<double>(e.peak_particles - r.particles_per_rank)), 1.0) << n;
    const double fraction = static_cast<double>(r.ghosts_per_rank) / static_cast<double>(r.particles_per_rank);
    EXPECT_GT(fraction, last_fraction) << "smaller parts carry more ghosts for their size";
    last_fraction = fraction;
    // Until the ghosts are all the others' particles (a part this small
    // holds everything, which the estimate says rather than hides).
    EXPECT_LE(r.memory_per_rank, one.memory_per_rank);
    if (n == 2) {
      EXPECT_LT(r.memory_per_rank, one.memory_per_rank);
    }
    // The first process holds the joined pictures, whatever the count; no particles are gathered.
    const wisp::SpreadEstimate two = wisp::spread_estimate(s, e, 2);
    EXPECT_GT(r.memory_first_rank, r.memory_per_rank);
    EXPECT_EQ(r.memory_first_rank - r.memory_per_rank, two.memory_first_rank - two.memory_per_rank) << n;
  }
  const auto dir = wisp::test::temp_dir("estimate-ranks");
  wisp::test::write_text(dir / "s.json", R"({"solver": {"particle_spacing": 0.01}, "output": {"frames": 2},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0, 0.5, 0], "size": [1.0, 1.0, 1.0]}}]})");
  const auto cli = wisp::test::run_cli("validate " + wisp::test::shell_word(dir / "s.json") + " --ranks 8");
  EXPECT_EQ(cli.exit_code, 0) << cli.err;
  EXPECT_NE(cli.out.find("spread over 8 processes (mpirun -np 8): " + std::to_string(wisp::spread_estimate(s, e, 8).particles_per_rank) + " particles"),
            std::string::npos) << cli.out;
}
