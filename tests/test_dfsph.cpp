// The dfsph pressure solver: it keeps smoke incompressible where WCSPH
// compresses it, conserves momentum, and its time step follows the flow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/solve_lists.h"
#include "sim/timestep.h"
#include "support.h"
#include "wisp/io.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using test::scene_from;

// Cold smoke (200 K in 293 K air sinks at about 4.6 m/s^2) filling the lower
// part of a closed box. Its weight compresses the bottom layers.
SceneDef cold_layer(const char* solver) {
  nlohmann::json s = nlohmann::json::parse(R"({
    "domain": {"min": [0, 0, 0], "max": [0.3, 0.4, 0.3], "boundary": "closed"},
    "ambient": {"temperature": 293.15, "gravity": [0, -9.81, 0]},
    "solver": {"particle_spacing": 0.02, "drag": 0, "cooling_rate": 0, "thermal_diffusivity": 0,
               "vorticity_confinement": 0, "turbulence": {"amplitude": 0}, "viscosity": 0.02},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0.15, 0.1, 0.15], "size": [0.3, 0.2, 0.3]},
                  "temperature": 200, "lifetime": 100}]
  })");
  s["solver"]["pressure_solver"] = solver;
  return scene_from(s.dump());
}

// Mean compression max(rho / rho0 - 1, 0) over the particles after `seconds`;
// a particle's rest density is its mass over the spacing cubed.
double mean_compression(const SceneDef& scene, double seconds) {
  World w(test::compiled(scene));
  EXPECT_FALSE(w.advance_to(seconds));
  const Particles& P = w.particles();
  const float* rho = P.f32(P.core().density).data();
  const float* m = P.f32(P.find("mass")).data();
  const double volume = std::pow(scene.solver.particle_spacing, 3.0);
  double sum = 0;
  for (std::size_t i = 0; i < P.size(); ++i) sum += std::max(0.0, rho[i] * volume / m[i] - 1.0);
  return sum / static_cast<double>(P.size());
}

TEST(Dfsph, KeepsASettlingColdLayerIncompressibleWhereWcsphCompressesIt) {
  const double wcsph = mean_compression(cold_layer("wcsph"), 0.5);
  const double dfsph = mean_compression(cold_layer("dfsph"), 0.5);
  std::printf("mean compression after 0.5 s: wcsph %.4f, dfsph %.4f\n", wcsph, dfsph);
  // WCSPH at stiffness 20 Pa per (kg/m^3): rho g' H / k is about 5 % at the
  // bottom of the 0.2 m layer, about 1 % averaged over it.
  EXPECT_GT(wcsph, 0.006);
  // dfsph's bound is 0.1 % on the predicted density; a step's motion adds a little.
  EXPECT_LT(dfsph, 0.005);
  EXPECT_LT(dfsph, wcsph / 4);
}

TEST(Dfsph, ConservesLinearMomentum) {
  // A jittered, moving cloud with no external force: the solves' pressure is
  // symmetric in each pair, as the WCSPH pressure is.
  SceneDef s = scene_from(R"({
    "domain": {"min": [-5, -5, -5], "max": [5, 5, 5], "boundary": "open"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "drag": 0, "vorticity_confinement": 0, "cooling_rate": 0,
               "turbulence": {"amplitude": 0}, "time_step": {"fixed": 0.002}, "pressure_solver": "dfsph"},
    "emitters": [{"mode": "burst", "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 0.15},
                  "position_jitter": 0.3, "velocity_jitter": 0.5, "temperature": 400, "lifetime": 100}]
  })");
  World w(test::compiled(s));
  double abs0 = 0;
  const double p0 = test::total_momentum(w.particles(), abs0);
  for (int k = 0; k < 100; ++k) ASSERT_FALSE(w.step(0.002));
  double abs1 = 0;
  const double p1 = test::total_momentum(w.particles(), abs1);
  EXPECT_LT(std::abs(p1 - p0), 1e-5 * abs1) << "momentum before " << p0 << ", after " << p1;
  // The solves did work: they ran beyond their two-iteration minimum at least once.
  EXPECT_GT(w.pressure_iterations(), 4u * 100u);
}

// A closed box filled with smoke at rest, nothing acting on it, with cell
// averages: the solves must leave it at rest. They corrected the cells'
// number density, up to 31 % over the rest density next to the walls on a
// lattice at rest, and the box blew up within a millisecond; they now correct
// their own sum over the particles (sim/solve_density.h). At ratio 1.0: at
// 1.5 this box kept 5.9e-7 J, near the limit, and the benchmark's larger
// block still diverges in both neighbour modes (in exact mode this box stirs
// itself up, 0.0019 J), since the smoke-only solves see the walls' share of
// the density but do not push against the walls (docs/performance.md).
TEST(Dfsph, WithCellAveragesAClosedBoxFullOfSmokeStaysAtRest) {
  const SceneDef s = scene_from(R"({
    "domain": {"min": [0, 0, 0], "max": [0.2, 0.2, 0.2], "boundary": "closed"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.01, "smoothing_ratio": 1.0, "pressure_solver": "dfsph", "drag": 0,
               "neighbours": "cell_average", "turbulence": {"amplitude": 0}},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0.1, 0.1, 0.1], "size": [0.2, 0.2, 0.2]},
                  "temperature": 293.15, "lifetime": 100}]
  })");
  World w(test::compiled(s));
  ASSERT_FALSE(w.advance_to(0.1));
  ASSERT_EQ(w.particles().size(), 8000u);
  const double energy = measure(w.particles(), s).kinetic_energy;  // the stats' figure
  std::printf("kinetic energy after 0.1 s: %.3g J\n", energy);
  // 8000 particles of 1.2e-6 kg: 1e-6 J is an rms speed of 1.4 cm/s.
  EXPECT_LT(energy, 1e-6);
}

TEST(Dfsph, StatsReportTheSolvesIterationsOnlyForDfsphScenes) {
  auto scene = nlohmann::json::parse(test::read_text(test::source_path("scenes/default.json")));
  const auto dir = test::temp_dir("dfsph-stats");
  for (const char* solver : {"dfsph", "wcsph"}) {
    scene["solver"]["pressure_solver"] = solver;
    const auto file = dir / (std::string(solver) + ".json");
    test::write_text(file, scene.dump());
    const auto r = test::run_cli("run " + file.string() + " --out " + (dir / solver).string() + " --frames 3 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream lines(test::read_text(dir / solver / "stats.jsonl"));
    std::string line, last;
    while (std::getline(lines, line)) last = line;
    const auto stats = nlohmann::json::parse(last);
    const char* per_frame[] = {"dfsph_divergence_iterations", "dfsph_density_iterations", "dfsph_density_error"};
    if (std::string(solver) == "dfsph") {
      ASSERT_TRUE(stats.contains("dfsph_iterations")) << last;
      EXPECT_GE(stats["dfsph_iterations"].get<double>(), 4.0);  // two solves of at least two corrections
      for (const char* key : per_frame) ASSERT_TRUE(stats.contains(key)) << key << ": " << last;
      EXPECT_GE(stats["dfsph_divergence_iterations"].get<double>(), 2.0);
      EXPECT_GE(stats["dfsph_density_iterations"].get<double>(), 2.0);
      EXPECT_GE(stats["dfsph_density_error"].get<double>(), 0.0);
      EXPECT_LE(stats["dfsph_density_error"].get<double>(), SolverDef{}.dfsph.max_density_error);
    } else {
      EXPECT_FALSE(stats.contains("dfsph_iterations")) << last;
      for (const char* key : per_frame) EXPECT_FALSE(stats.contains(key)) << key << ": " << last;
    }
  }
}

// Sets an environment variable for the life of one World's construction
// (the solver reads its comparison switches there).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { setenv(name, value, 1); }
  ~ScopedEnv() { unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
};

World world_with(const SceneDef& scene, const char* env, const char* value) {
  const ScopedEnv set(env, value);
  return World(test::compiled(scene));
}

// The cold layer once it has settled (0.4 s), then what the solves did over
// the next 0.1 s.
SolverStats settled_layer_solves(World w) {
  EXPECT_FALSE(w.advance_to(0.4));
  (void)w.take_solver_stats();
  EXPECT_FALSE(w.advance_to(0.5));
  return w.take_solver_stats();
}

TEST(Dfsph, WarmStartCutsTheIterationsOfASettledLayer) {
  // Bounds tight enough that a cold start needs more than the two corrections
  // every solve makes (at the default 0.1 % both starts need only those).
  SceneDef scene = cold_layer("dfsph");
  scene.solver.dfsph.max_density_error = 1e-5f;
  scene.solver.dfsph.max_divergence_error = 1e-5f;
  const SolverStats warm = settled_layer_solves(World(test::compiled(scene)));
  const SolverStats cold = settled_layer_solves(world_with(scene, "WISP_DFSPH_WARM_START", "off"));
  ASSERT_GT(warm.steps, 10u);
  ASSERT_EQ(warm.steps, cold.steps);  // fixed by the flow's speed, which the solves keep small
  const auto per_step = [](const SolverStats& s, uint64_t it) { return static_cast<double>(it) / static_cast<double>(s.steps); };
  std::printf("iterations per step, warm / cold start: divergence %.2f / %.2f, density %.2f / %.2f\n",
              per_step(warm, warm.divergence_iterations), per_step(cold, cold.divergence_iterations),
              per_step(warm, warm.density_iterations), per_step(cold, cold.density_iterations));
  // The pressure that holds up the layer's weight is about the same every
  // step: starting from half of it (sim/pressure_solve.cpp says why half)
  // leaves less to iterate for in the divergence solve. The density solve
  // needs about its minimum of two corrections either way here.
  EXPECT_LT(per_step(warm, warm.divergence_iterations), 0.9 * per_step(cold, cold.divergence_iterations));
  EXPECT_LT(per_step(warm, warm.density_iterations), 1.1 * per_step(cold, cold.density_iterations));
  EXPECT_LT(warm.divergence_iterations + warm.density_iterations, cold.divergence_iterations + cold.density_iterations);
}

TEST(Dfsph, ASettledLayerKeepsItsMeanCompressionWithinTheBound) {
  const SceneDef scene = cold_layer("dfsph");
  const SolverStats s = settled_layer_solves(World(test::compiled(scene)));
  ASSERT_GT(s.steps, 0u);
  const double error = s.density_error / static_cast<double>(s.steps);
  std::printf("mean compression the density solve left: %.2e (bound %.0e)\n", error,
              static_cast<double>(scene.solver.dfsph.max_density_error));
  EXPECT_GT(error, 0.0);  // the layer's weight compresses it: there is something to hold
  EXPECT_LE(error, scene.solver.dfsph.max_density_error);
  // Within the bound by converging, not by running out of iterations.
  EXPECT_LT(s.density_iterations, s.steps * static_cast<uint64_t>(scene.solver.dfsph.max_iterations));
}

TEST(Dfsph, KeptNeighbourListsGiveTheSearchingPassesResultsBitForBit) {
  // The lists are the search's own, padded the same way, so every sum is
  // taken over the same terms in the same order.
  SceneDef scene = cold_layer("dfsph");
  World kept(test::compiled(scene));
  World searched = world_with(scene, "WISP_DFSPH_LISTS", "search");
  for (int k = 0; k < 20; ++k) {
    ASSERT_FALSE(kept.step(0.004));
    ASSERT_FALSE(searched.step(0.004));
  }
  EXPECT_GE(kept.pressure_iterations(), 4u * 20u);  // the solves ran
  EXPECT_EQ(kept.pressure_iterations(), searched.pressure_iterations());
  EXPECT_TRUE(kept.save_state() == searched.save_state()) << "the states differ";
}

TEST(Dfsph, InAirTheForcesAndTheExchangeWalkTheKeptListsBitForBit) {
  // Between the step's two solves the particles do not move, so the forces
  // and the exchange of species and aerosol between the warm smoke and the
  // air walk the lists the divergence solve kept. A neighbour missed, added
  // or taken twice would change the viscous, conductive or mixing sums.
  const SceneDef scene = scene_from(R"({
    "domain": {"min": [0, 0, 0], "max": [0.2, 0.3, 0.2], "boundary": "closed"},
    "ambient": {"air": true, "temperature": 293.15},
    "solver": {"particle_spacing": 0.02, "viscosity": 0.01, "thermal_diffusivity": 0.001,
               "mixing_diffusivity": 0.001, "vorticity_confinement": 0.2, "turbulence": {"amplitude": 0}},
    "compositions": {"warm": {"aerosol": {"loading": 0.005}}},
    "emitters": [{"mode": "burst", "composition": "warm", "temperature": 400, "lifetime": 100,
                  "shape": {"type": "sphere", "center": [0.1, 0.1, 0.1], "radius": 0.05}}]
  })");
  World kept(test::compiled(scene));
  World searched = world_with(scene, "WISP_DFSPH_LISTS", "search");
  auto carrying_aerosol = [&kept] {
    const Particles& P = kept.particles();
    std::size_t n = 0;
    for (float a : P.f32(P.find("aerosol_warm"))) n += a > 0 ? 1 : 0;
    return n;
  };
  ASSERT_FALSE(kept.step(0.004));
  ASSERT_FALSE(searched.step(0.004));
  const std::size_t smoke = carrying_aerosol();
  ASSERT_GT(smoke, 0u);
  for (int k = 1; k < 15; ++k) {
    ASSERT_FALSE(kept.step(0.004));
    ASSERT_FALSE(searched.step(0.004));
  }
  // The exchange ran: the air beside the smoke took some of its aerosol.
  EXPECT_GT(carrying_aerosol(), smoke) << "no air particle took aerosol: the exchange did not run";
  EXPECT_EQ(kept.pressure_iterations(), searched.pressure_iterations());
  EXPECT_TRUE(kept.save_state() == searched.save_state()) << "the states differ";
}

TEST(Dfsph, KeptListsKeepAnEighthMoreRoomThanTheyHoldNotTwice) {
  // Filled by appending, a list grows by doubling: 70 000 entries end in room
  // for 131 072. Kept whole, that is most of what air mode holds a particle.
  std::vector<uint32_t> list;
  for (uint32_t k = 0; k < 70000; ++k) list.push_back(k);
  ASSERT_GT(list.capacity(), list.size() + list.size() / 2);
  keep_room(list);
  ASSERT_EQ(list.size(), 70000u);
  EXPECT_EQ(list.capacity(), 70000u + 70000u / 8);
  for (uint32_t k = 0; k < 70000; ++k) ASSERT_EQ(list[k], k);
  // The next step's lists, a little longer, fit in that room: neither filling
  // them nor keeping their room copies them.
  const uint32_t* before = list.data();
  list.clear();
  for (uint32_t k = 0; k < 72000; ++k) list.push_back(k);
  keep_room(list);
  EXPECT_EQ(list.data(), before);
  EXPECT_EQ(list.capacity(), 70000u + 70000u / 8);
}

TEST(Dfsph, TimeStepFollowsTheFlowNotASoundSpeed) {
  SolverDef sv;
  sv.particle_spacing = 0.02f;
  sv.viscosity = 0;
  sv.thermal_diffusivity = 0;
  sv.mixing_diffusivity = 0;
  sv.time_step.max = 1.0f;
  const double h = sv.h(), vmax = 0.5;
  sv.pressure_solver = PressureSolver::wcsph;
  EXPECT_NEAR(stable_dt_bound(sv, vmax, 0), sv.time_step.cfl * h / (std::sqrt(sv.stiffness) + vmax), 1e-9);
  sv.pressure_solver = PressureSolver::dfsph;
  EXPECT_NEAR(stable_dt_bound(sv, vmax, 0), sv.time_step.cfl * h / vmax, 1e-9);
  // Nothing moving: the step is the largest allowed.
  EXPECT_DOUBLE_EQ(stable_dt_bound(sv, 0, 0), sv.time_step.max);
}

}  // namespace
}  // namespace wisp
