// Physical checks of the solver against theory (docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/rng.h"
#include "physics/turbulence.h"
#include "support.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using test::scene_from;

float speed(const Particles& P, std::size_t i) {
  const auto& c = P.core();
  const float vx = P.f32(c.vx)[i], vy = P.f32(c.vy)[i], vz = P.f32(c.vz)[i];
  return std::sqrt(vx * vx + vy * vy + vz * vz);
}

TEST(LatticeAtRest, InteriorDensityIsRestDensityAndItStaysAtRest) {
  auto loaded = load_scene_file(test::source_path("scenes/lattice_at_rest.json"));
  ASSERT_TRUE(loaded) << loaded.error().text();
  World w(test::compiled(*loaded));
  const Particles& P = w.particles();
  const auto& c = P.core();
  const SceneDef& s = w.scene();
  const float margin = 2.5f * s.solver.support();  // beyond the surface layers that lack neighbours
  std::vector<uint32_t> interior_ids;
  std::vector<Vec3> start(P.size());
  int interior = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 x{P.f32(c.x)[i], P.f32(c.y)[i], P.f32(c.z)[i]};
    start[P.u32(c.id)[i]] = x;
    bool inside = true;
    for (int a = 0; a < 3; ++a) inside = inside && x[a] > s.domain.min[a] + margin && x[a] < s.domain.max[a] - margin;
    if (!inside) continue;
    ++interior;
    EXPECT_NEAR(P.f32(c.density)[i], s.solver.rest_density, 0.01 * s.solver.rest_density);
  }
  ASSERT_GT(interior, 50);

  ASSERT_FALSE(w.advance_to(1.0));
  float vmax = 0, dmax = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    vmax = std::max(vmax, speed(P, i));
    const Vec3 x{P.f32(c.x)[i], P.f32(c.y)[i], P.f32(c.z)[i]};
    dmax = std::max(dmax, length(x - start[P.u32(c.id)[i]]));
  }
  const float sound = std::sqrt(s.solver.stiffness);
  std::printf("lattice at rest after 1 s: max speed %.3g m/s (sound speed %.3g), max displacement %.3g spacings\n",
              vmax, sound, dmax / s.solver.particle_spacing);
  EXPECT_LT(vmax, 1e-3f * sound) << "a lattice at rest must stay at rest";
  EXPECT_LT(dmax, 0.1f * s.solver.particle_spacing);
}

TEST(Momentum, PairForcesConserveLinearMomentum) {
  // A jittered cloud with random velocities and no external force: only
  // pressure, viscosity and heat act, and they are pairwise antisymmetric.
  SceneDef s = scene_from(R"({
    "domain": {"min": [-5, -5, -5], "max": [5, 5, 5], "boundary": "open"},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "drag": 0, "vorticity_confinement": 0, "cooling_rate": 0,
               "turbulence": {"amplitude": 0}, "time_step": {"fixed": 0.001}},
    "emitters": [{"mode": "burst", "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 0.15},
                  "position_jitter": 0.3, "velocity_jitter": 0.5, "temperature": 400, "lifetime": 100}]
  })");
  World w(test::compiled(s));
  const Particles& P = w.particles();
  double abs0 = 0;
  const double p0 = test::total_momentum(P, abs0);
  ASSERT_GT(P.size(), 1000u);
  for (int k = 0; k < 200; ++k) ASSERT_FALSE(w.step(0.001));
  double abs1 = 0;
  const double p1 = test::total_momentum(P, abs1);
  std::printf("momentum of %zu particles: |P| %.3g -> %.3g kg m/s; sum |m v| %.3g; drift / sum = %.2g\n", P.size(), p0,
              p1, abs1, std::abs(p1 - p0) / abs1);
  EXPECT_LT(std::abs(p1 - p0), 1e-5 * abs1) << "momentum before " << p0 << ", after " << p1;
  EXPECT_GT(abs1, 0.0);
  // The pressure did work: the cloud is not frozen, so the test measures something.
  EXPECT_GT(w.mean_neighbours(), 20.0);
}

// A single particle, far from any other: only its own-state terms act.
// `solver` and `ambient` override the quiet defaults below.
World lone_particle(float temperature, const nlohmann::json& solver = nlohmann::json::object(),
                    const nlohmann::json& ambient = nlohmann::json::object()) {
  nlohmann::json scene = nlohmann::json::parse(R"({
    "domain": {"min": [-100, -100, -100], "max": [100, 100, 100]},
    "ambient": {"temperature": 300, "gravity": [0, -9.81, 0]},
    "solver": {"particle_spacing": 0.02, "drag": 0, "cooling_rate": 0, "turbulence": {"amplitude": 0},
               "vorticity_confinement": 0},
    "emitters": [{"mode": "burst", "shape": {"type": "point", "center": [0, 0, 0]}, "lifetime": 100}]
  })");
  scene["emitters"][0]["temperature"] = temperature;
  scene["solver"].update(solver);
  scene["ambient"].update(ambient);
  return World(test::compiled(scene_from(scene.dump())));
}

TEST(Buoyancy, HotRisesAmbientStaysColdSinks) {
  for (float T : {600.0f, 300.0f, 200.0f}) {
    World w = lone_particle(T);
    ASSERT_EQ(w.particles().size(), 1u);
    const double dt = 1e-3;
    for (int k = 0; k < 100; ++k) ASSERT_FALSE(w.step(dt));
    const auto& c = w.particles().core();
    const double vy = w.particles().f32(c.vy)[0];
    // a = g (1 - T / T_a), exactly, for a parcel with no neighbours and no drag.
    const double expected = -9.81 * (1.0 - T / 300.0) * 0.1;
    EXPECT_NEAR(vy, expected, 1e-4 + 1e-4 * std::abs(expected)) << "T = " << T;
    const float y = w.particles().f32(c.y)[0];
    if (T > 300) {
      EXPECT_GT(y, 0.0f);
    } else if (T == 300) {
      EXPECT_EQ(y, 0.0f);
    } else {
      EXPECT_LT(y, 0.0f);
    }
  }
}

TEST(Drag, ReachesTheWindWithTheRightTimeConstant) {
  // At ambient temperature, at rest in a wind of 2 m/s, drag 4/s: v(t) = w (1 - e^{-4t}).
  World w = lone_particle(300.0f, {{"drag", 4.0}}, {{"wind", {2, 0, 0}}});
  const auto& c = w.particles().core();
  for (double t_check : {0.1, 0.25, 0.5, 1.0}) {
    ASSERT_FALSE(w.advance_to(t_check));
    const double v = w.particles().f32(c.vx)[0];
    const double expected = 2.0 * (1.0 - std::exp(-4.0 * t_check));
    std::printf("drag: t = %.2f s, v = %.5f m/s, w (1 - exp(-c t)) = %.5f m/s\n", t_check, v, expected);
    EXPECT_NEAR(v, expected, 0.01 * 2.0) << "t = " << t_check;
  }
}

TEST(Cooling, RelaxesTowardAmbient) {
  World w = lone_particle(600.0f, {{"cooling_rate", 0.5}, {"buoyancy_scale", 0}});
  ASSERT_FALSE(w.advance_to(2.0));
  const auto& c = w.particles().core();
  const double T = w.particles().f32(c.temperature)[0];
  EXPECT_NEAR(T, 300.0 + 300.0 * std::exp(-0.5 * 2.0), 0.01 * 300.0);
}

TEST(Turbulence, CurlNoiseIsDivergenceFreeAndNotZero) {
  TurbulenceDef def;
  def.amplitude = 1.0f;
  def.scale = 0.2f;
  def.frequency = 1.0f;
  Pcg32 rng(3, 0);
  double sum_div = 0, sum_grad = 0;
  const float e = 1e-3f;
  for (int k = 0; k < 200; ++k) {
    const Vec3 x{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double t = rng.uniform(0, 3);
    auto a = [&](Vec3 p) { return turbulence_acceleration(def, p, t); };
    const Vec3 dx = (a(x + Vec3{e, 0, 0}) - a(x - Vec3{e, 0, 0})) / (2 * e);
    const Vec3 dy = (a(x + Vec3{0, e, 0}) - a(x - Vec3{0, e, 0})) / (2 * e);
    const Vec3 dz = (a(x + Vec3{0, 0, e}) - a(x - Vec3{0, 0, e})) / (2 * e);
    sum_div += std::abs(dx.x + dy.y + dz.z);
    sum_grad += std::abs(dx.x) + std::abs(dy.y) + std::abs(dz.z);
  }
  EXPECT_GT(sum_grad, 1.0);
  EXPECT_LT(sum_div, 0.02 * sum_grad);
}

TEST(Turbulence, VectorisedRunGivesTheOnePointValuesBitForBit) {
  // add_turbulence runs whichever of its AVX-512, AVX2 or baseline builds the
  // CPU has; each must match the scalar function exactly, or results would
  // depend on the machine.
  TurbulenceDef def;
  def.amplitude = 0.7f;
  def.scale = 0.15f;
  Pcg32 rng(9, 0);
  const uint32_t n = 5000;
  std::vector<float> x(n), y(n), z(n), ax(n, 0.0f), ay(n, 0.0f), az(n, 0.0f);
  for (uint32_t i = 0; i < n; ++i) {
    x[i] = rng.uniform(-3, 3); y[i] = rng.uniform(-1, 4); z[i] = rng.uniform(-3, 3);
  }
  const double t = 1.37;
  add_turbulence(def, t, n, x.data(), y.data(), z.data(), ax.data(), ay.data(), az.data());
  int nonzero = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const Vec3 a = turbulence_acceleration(def, {x[i], y[i], z[i]}, t);
    ASSERT_EQ(a.x, ax[i]) << i;
    ASSERT_EQ(a.y, ay[i]) << i;
    ASSERT_EQ(a.z, az[i]) << i;
    nonzero += length(a) > 1e-3f;
  }
  EXPECT_GT(nonzero, static_cast<int>(n) / 2);
}

TEST(Turbulence, ChangesWithTimeAndSeed) {
  TurbulenceDef def;
  const Vec3 x{0.3f, 0.1f, -0.2f};
  const Vec3 a0 = turbulence_acceleration(def, x, 0.0);
  EXPECT_GT(length(a0 - turbulence_acceleration(def, x, 2.5)), 1e-3f);
  TurbulenceDef other = def;
  other.seed = 2;
  EXPECT_GT(length(a0 - turbulence_acceleration(other, x, 0.0)), 1e-3f);
  def.amplitude = 0;
  EXPECT_EQ(length(turbulence_acceleration(def, x, 0.0)), 0.0f);
}

}  // namespace
}  // namespace wisp
