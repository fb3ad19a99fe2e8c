// Containers and moving, thin and combined colliders: no particle is ever
// inside a solid (after every step), none is lost from a closed container,
// moving walls push the smoke, a lattice at rest against a wall stays at its
// rest density, culling saves queries, and keyframes put a collider where
// they say.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support.h"
#include "wisp/world.h"

namespace wisp {
namespace {

Vec3 position(const Particles& P, std::size_t i) {
  const auto& c = P.core();
  return {P.f32(c.x)[i], P.f32(c.y)[i], P.f32(c.z)[i]};
}

Vec3 velocity(const Particles& P, std::size_t i) {
  const auto& c = P.core();
  return {P.f32(c.vx)[i], P.f32(c.vy)[i], P.f32(c.vz)[i]};
}

// The particle deepest into collider c's solid (the least signed distance to
// its fluid region): negative means a particle is where none may be.
struct Deepest {
  float distance = 1e30f;
  Vec3 x{0, 0, 0};
  uint32_t id = 0;
};

Deepest deepest(const World& w, std::size_t c) {
  const Particles& P = w.particles();
  Deepest d;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 x = position(P, i);
    const float dist = w.collider_distance(c, x);
    if (dist < d.distance) d = {dist, x, P.u32(P.core().id)[i]};
  }
  return d;
}

std::string where(const World& w, const Deepest& d) {
  char text[200];
  std::snprintf(text, sizeof text, "particle %u at (%.5f, %.5f, %.5f) is %.3g m inside, at t = %.4f s, step %llu",
                d.id, static_cast<double>(d.x.x), static_cast<double>(d.x.y), static_cast<double>(d.x.z),
                static_cast<double>(-d.distance), w.time(), static_cast<unsigned long long>(w.step_count()));
  return text;
}

// Steps with the stable time step until t_end, asserting after every step
// that no particle is inside collider c.
void step_and_check_outside(World& w, std::size_t c, double t_end) {
  while (w.time() < t_end) {
    ASSERT_FALSE(w.step(w.stable_dt()));
    const Deepest d = deepest(w, c);
    ASSERT_GE(d.distance, 0.0f) << where(w, d);
  }
}

// Positions by particle id, for comparing runs.
std::vector<Vec3> positions_by_id(const Particles& P) {
  std::vector<Vec3> out(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const uint32_t id = P.u32(P.core().id)[i];
    if (id >= out.size()) out.resize(id + 1);
    out[id] = position(P, i);
  }
  return out;
}

// A scene with one collider and one burst box emitter; `extra` is spliced
// into the solver object.
std::string burst_scene(const std::string& domain, const std::string& emitter_box, const std::string& colliders,
                        const std::string& extra = "", const std::string& emitter_extra = "") {
  return R"({"domain": )" + domain + R"(, "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "turbulence": {"amplitude": 0}, "drag": 0)" + extra + R"(},
    "emitters": [{"mode": "burst", "lifetime": 1000, "temperature": 293.15,
                  "shape": {"type": "box", )" + emitter_box + "}" + emitter_extra + R"(}],
    "colliders": )" + colliders + "}";
}

// ---------------------------------------------------------------------------
// A closed container keeps every particle through strong turbulence.

// Fills the container with a burst (the emitter box is larger; what lies
// outside is left out), stirs it hard for 10 000 steps and checks after
// every step that the count holds and every particle is inside; then that 1
// and 2 threads agree.
void expect_container_holds(const std::string& container_shape, const std::string& emitter_box) {
  const std::string json = R"({
    "domain": {"min": [-0.3, -0.1, -0.3], "max": [0.3, 0.5, 0.3], "boundary": "open"},
    "solver": {"particle_spacing": 0.02, "drag": 0,
               "turbulence": {"amplitude": 8, "scale": 0.04, "frequency": 4}},
    "emitters": [{"mode": "burst", "lifetime": 1e6, "temperature": 340, "velocity_jitter": 1.0,
                  "shape": {"type": "box", )" + emitter_box + R"(}}],
    "colliders": [{"role": "container", "shape": )" + container_shape + "}]}";
  constexpr int kSteps = 10000;
  std::vector<std::vector<Vec3>> finals;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    World w(test::compiled(test::scene_from(json)));
    const std::size_t n0 = w.particles().size();
    ASSERT_GT(n0, 150u);
    const Deepest d0 = deepest(w, 0);
    ASSERT_GE(d0.distance, 0.0f) << "emitted outside the container: " << where(w, d0);
    float fastest = 0;
    for (int k = 1; k <= kSteps; ++k) {
      ASSERT_FALSE(w.step(w.stable_dt())) << "threads " << threads << ", step " << k;
      ASSERT_EQ(w.particles().size(), n0) << "particles lost by step " << k << " (" << threads << " threads)";
      const Deepest d = deepest(w, 0);
      ASSERT_GE(d.distance, 0.0f) << threads << " threads: " << where(w, d);
      if (k % 100 == 0) {
        for (std::size_t i = 0; i < n0; ++i) fastest = std::max(fastest, length(velocity(w.particles(), i)));
      }
    }
    std::printf("container, %d thread(s): %zu particles, %d steps to t = %.2f s, fastest %.2f m/s, %.0f us a step\n",
                threads, n0, kSteps, w.time(), static_cast<double>(fastest), 1e6 * w.profile().total() / kSteps);
    EXPECT_GT(fastest, 0.3f) << "the turbulence should stir the smoke";
    finals.push_back(positions_by_id(w.particles()));
  }
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(finals[0].size(), finals[1].size());
  int differ = 0;
  for (std::size_t i = 0; i < finals[0].size(); ++i) differ += finals[0][i] != finals[1][i] ? 1 : 0;
  EXPECT_EQ(differ, 0) << "particles end in different places at 1 and 2 threads";
}

TEST(Containers, ClosedCylinderHoldsStirredSmoke) {
  expect_container_holds(R"({"type": "cylinder", "center": [0, 0.1, 0], "radius": 0.06, "height": 0.12})",
                         R"("center": [0, 0.1, 0], "size": [0.12, 0.12, 0.12])");
}

TEST(Containers, UnionBottleHoldsStirredSmoke) {
  // Body, shoulder (a cone) and neck, the neck capped: a closed bottle.
  expect_container_holds(R"({"type": "union", "children": [
      {"type": "cylinder", "center": [0, 0.05, 0], "radius": 0.06, "height": 0.1},
      {"type": "cone", "center": [0, 0.12, 0], "radius": 0.06, "top_radius": 0.03, "height": 0.04},
      {"type": "cylinder", "center": [0, 0.16, 0], "radius": 0.03, "height": 0.04}]})",
                         R"("center": [0, 0.09, 0], "size": [0.12, 0.18, 0.12])");
}

// ---------------------------------------------------------------------------
// A union container is the union of its parts: where two parts meet inside
// it there is no wall. Hot smoke filling the lower of two stacked boxes
// rises into the upper one as freely as in one box of the same shape, and a
// lattice across the seam has the density it has in the one box.

struct SeamRun {
  float density_at_seam = 0;  // mean over the two layers next to y = 0.2, of a lattice filling the container
  double upper_share = 0;     // of hot smoke that filled the lower half, the fraction above y = 0.2 after 1 s
};

SeamRun run_stacked(const std::string& container_shape) {
  const auto scene = [&](const std::string& fill, float temperature) {
    return test::scene_from(R"({
      "domain": {"min": [-0.2, -0.1, -0.2], "max": [0.2, 0.5, 0.2], "boundary": "open"},
      "solver": {"particle_spacing": 0.02, "drag": 0, "turbulence": {"amplitude": 0}},
      "emitters": [{"mode": "burst", "lifetime": 1000, "temperature": )" + std::to_string(temperature) + R"(,
                    "shape": {"type": "box", )" + fill + R"(}}],
      "colliders": [{"role": "container", "shape": )" + container_shape + "}]}");
  };
  SeamRun r;
  {
    const World w(test::compiled(scene(R"("center": [0, 0.2, 0], "size": [0.2, 0.4, 0.2])", 293.15f)));
    const Particles& P = w.particles();
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Vec3 x = position(P, i);
      if (std::abs(x.x) > 0.05f || std::abs(x.z) > 0.05f || std::abs(x.y - 0.2f) > 0.015f) continue;
      sum += P.f32(P.core().density)[i];
      ++n;
    }
    EXPECT_GT(n, 10);
    r.density_at_seam = static_cast<float>(sum / std::max(n, 1));
  }
  World w(test::compiled(scene(R"("center": [0, 0.1, 0], "size": [0.2, 0.2, 0.2])", 450.0f)));
  EXPECT_FALSE(w.advance_to(1.0));
  const Particles& P = w.particles();
  int up = 0;
  for (std::size_t i = 0; i < P.size(); ++i) up += position(P, i).y > 0.2f ? 1 : 0;
  r.upper_share = static_cast<double>(up) / static_cast<double>(std::max<std::size_t>(P.size(), 1));
  return r;
}

TEST(Containers, UnionOfStackedBoxesHasNoWallWhereTheyMeet) {
  const SeamRun one = run_stacked(R"({"type": "box", "center": [0, 0.2, 0], "size": [0.2, 0.4, 0.2]})");
  const SeamRun two = run_stacked(R"({"type": "union", "children": [
      {"type": "box", "center": [0, 0.1, 0], "size": [0.2, 0.2, 0.2]},
      {"type": "box", "center": [0, 0.3, 0], "size": [0.2, 0.2, 0.2]}]})");
  std::printf("one box: density at y = 0.2 %.4f, hot smoke above it after 1 s %.3f\n",
              static_cast<double>(one.density_at_seam), one.upper_share);
  std::printf("union:   density at the seam %.4f, hot smoke above it after 1 s %.3f\n",
              static_cast<double>(two.density_at_seam), two.upper_share);
  EXPECT_NEAR(two.density_at_seam, one.density_at_seam, 0.01f * one.density_at_seam)
      << "the union's inner seam acts as a wall in the density";
  EXPECT_GT(one.upper_share, 0.1) << "the hot smoke should rise past y = 0.2 in one box";
  EXPECT_GT(two.upper_share, 0.5 * one.upper_share) << "the union's inner seam holds the hot smoke back";
}

// ---------------------------------------------------------------------------
// A keyframed lid pressing down into smoke never lets a particle inside.

void expect_lid_keeps_out(const std::string& interpolation) {
  omp_set_num_threads(2);
  World w(test::compiled(test::scene_from(burst_scene(
      R"({"min": [-0.15, 0, -0.15], "max": [0.15, 0.4, 0.15], "boundary": "closed"})",
      R"("center": [0, 0.14, 0], "size": [0.3, 0.28, 0.3])",
      R"([{"shape": {"type": "box", "center": [0, 0.35, 0], "size": [0.2, 0.03, 0.2]},
          "motion": {"interpolation": ")" + interpolation + R"(",
                     "keyframes": [{"time": 0.05, "position": [0, 0, 0]},
                                   {"time": 0.25, "position": [0, -0.25, 0]}]}}])"))));
  ASSERT_GT(w.particles().size(), 3000u);
  step_and_check_outside(w, 0, 0.4);
  // It went all the way down: its bottom is now at y = 0.085, in the smoke's
  // first layers, which it pushed aside.
  EXPECT_NEAR(w.collider_distance(0, {0, 0, 0}), 0.085f, 1e-4f);
  int below = 0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    const Vec3 x = position(w.particles(), i);
    below += std::abs(x.x) < 0.08f && std::abs(x.z) < 0.08f && x.y < 0.085f ? 1 : 0;
  }
  EXPECT_GT(below, 0);
}

TEST(Containers, MovingLidNeverLetsAParticleInside) { expect_lid_keeps_out("linear"); }
TEST(Containers, SmoothlyMovingLidNeverLetsAParticleInside) { expect_lid_keeps_out("smooth"); }

TEST(Containers, LidDescendingIntoAnOpenTopContainerNeverLetsAParticleInside) {
  // A shell box open at the top holds the smoke; the lid goes down into it.
  omp_set_num_threads(2);
  World w(test::compiled(test::scene_from(burst_scene(
      R"({"min": [-0.2, -0.05, -0.2], "max": [0.2, 0.5, 0.2], "boundary": "open"})",
      R"("center": [0, 0.13, 0], "size": [0.24, 0.24, 0.24])",
      R"([{"role": "obstacle", "shape": {"type": "shell", "thickness": 0.02, "open": "+y",
                         "children": [{"type": "box", "center": [0, 0.14, 0], "size": [0.28, 0.3, 0.28]}]}},
          {"shape": {"type": "box", "center": [0, 0.33, 0], "size": [0.16, 0.03, 0.16]},
           "motion": {"keyframes": [{"time": 0, "position": [0, 0, 0]},
                                    {"time": 0.2, "position": [0, -0.2, 0]}]}}])"))));
  ASSERT_GT(w.particles().size(), 1000u);
  while (w.time() < 0.35) {
    ASSERT_FALSE(w.step(w.stable_dt()));
    for (std::size_t c : {0u, 1u}) {
      const Deepest d = deepest(w, c);
      ASSERT_GE(d.distance, 0.0f) << "collider " << c << ": " << where(w, d);
    }
  }
}

// ---------------------------------------------------------------------------
// A blade thinner than the spacing, turning fast, never lets a particle
// inside, and stirs the smoke the way it turns.

TEST(Containers, RotatingBladeNeverLetsAParticleInsideAndStirsTheSmoke) {
  omp_set_num_threads(2);
  const float omega = 15.0f;  // rad/s about +z: the tip moves at 3.75 m/s across the blade's 0.01 m
  World w(test::compiled(test::scene_from(burst_scene(
      R"({"min": [-0.3, -0.3, -0.06], "max": [0.3, 0.3, 0.06], "boundary": "closed"})",
      R"("center": [0, 0, 0], "size": [0.6, 0.6, 0.12])",
      R"([{"shape": {"type": "box", "center": [0, 0, 0], "size": [0.5, 0.01, 0.08]},
          "motion": {"angular_velocity": [0, 0, 15]}}])"))));
  const Particles& P = w.particles();
  ASSERT_GT(P.size(), 4000u);
  step_and_check_outside(w, 0, 0.4);
  // Angular momentum about the axis, against that of the smoke turning
  // rigidly with the blade.
  const auto mass = P.f32(P.find("mass"));
  double L = 0, rigid = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 x = position(P, i), v = velocity(P, i);
    L += mass[i] * (x.x * v.y - x.y * v.x);
    rigid += mass[i] * (x.x * x.x + x.y * x.y) * omega;
  }
  std::printf("blade: after %.2f s the smoke's angular momentum is %.3f of rigid rotation with the blade\n", w.time(),
              L / rigid);
  EXPECT_GT(L, 0.05 * rigid) << "the blade should drag the smoke around with it";
}

// ---------------------------------------------------------------------------
// A wall thinner than the spacing stops particles shot at it.

void expect_thin_wall_stops(float speed, const std::string& rotation, const std::string& time_step) {
  omp_set_num_threads(2);
  const float angle = rotation.empty() ? 0.0f : 30.0f * 3.14159265f / 180.0f;
  const std::string rot = rotation.empty() ? "" : R"(, "rotation": )" + rotation;
  const std::string v = std::to_string(speed);
  World w(test::compiled(test::scene_from(burst_scene(
      R"({"min": [-0.2, -0.2, -0.2], "max": [0.2, 0.2, 0.2], "boundary": "closed"})",
      R"("center": [-0.1, 0, 0], "size": [0.1, 0.1, 0.1])",
      R"([{"shape": {"type": "box", "center": [0, 0, 0], "size": [0.004, 0.6, 0.6])" + rot + R"(}}])",
      R"(, "max_speed": 1000)" + time_step,
      R"(, "velocity": [)" + v + R"(, 0, 0], "velocity_jitter": )" + std::to_string(0.2f * speed)))));
  const Particles& P = w.particles();
  ASSERT_EQ(P.size(), 125u);
  const Vec3 n{std::cos(angle), std::sin(angle), 0};  // the wall's normal, toward the far side
  float fastest = 0;
  for (std::size_t i = 0; i < P.size(); ++i) fastest = std::max(fastest, length(velocity(P, i)));
  double longest_step = 0;
  while (w.time() < 0.3) {
    const double dt = w.stable_dt();
    longest_step = std::max(longest_step, dt * static_cast<double>(fastest));
    ASSERT_FALSE(w.step(dt));
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Vec3 x = position(P, i);
      ASSERT_LT(dot(x, n), 0.0f) << "a particle got through at t = " << w.time() << ": (" << x.x << ", " << x.y
                                 << ", " << x.z << "), shot at " << speed << " m/s";
    }
    const Deepest d = deepest(w, 0);
    ASSERT_GE(d.distance, 0.0f) << where(w, d);
  }
  std::printf("thin wall, %.0f m/s%s%s: fastest %.2f m/s, up to %.1f mm a step (wall 4 mm), %llu steps\n",
              static_cast<double>(speed), rotation.empty() ? "" : ", tilted", time_step.empty() ? "" : ", fixed step",
              static_cast<double>(fastest), 1e3 * longest_step, static_cast<unsigned long long>(w.step_count()));
}

TEST(Containers, ThinWallStopsFastParticles) {
  expect_thin_wall_stops(5.0f, "", "");
  expect_thin_wall_stops(10.0f, "", "");
  expect_thin_wall_stops(10.0f, R"({"axis": [0, 0, 1], "angle": 30})", "");
  // A fixed step that moves the fastest a spacing at a time.
  expect_thin_wall_stops(10.0f, "", R"(, "time_step": {"fixed": 0.0016})");
}

// ---------------------------------------------------------------------------
// A porous wall lets about its porosity through (so porous colliders are
// left out of the inside checks above).

TEST(Containers, PorousThinWallLetsItsPorosityThrough) {
  omp_set_num_threads(2);
  World w(test::compiled(test::scene_from(burst_scene(
      R"({"min": [-0.2, -0.2, -0.2], "max": [0.2, 0.2, 0.2], "boundary": "closed"})",
      R"("center": [-0.1, 0, 0], "size": [0.1, 0.1, 0.1])",
      R"([{"shape": {"type": "box", "center": [0, 0, 0], "size": [0.004, 0.6, 0.6]}, "porosity": 0.5}])", "",
      R"(, "velocity": [5, 0, 0])"))));
  // Until those that passed reach the far wall (the way back is as open to them).
  ASSERT_FALSE(w.advance_to(0.06));
  const Particles& P = w.particles();
  int through = 0;
  for (std::size_t i = 0; i < P.size(); ++i) through += position(P, i).x > 0 ? 1 : 0;
  const double share = static_cast<double>(through) / static_cast<double>(P.size());
  std::printf("porous wall, porosity 0.5: %.2f of the particles went through\n", share);
  EXPECT_GT(share, 0.3);
  EXPECT_LT(share, 0.7);
}

// ---------------------------------------------------------------------------
// A lattice at rest against walls keeps its rest density and stays put.

void expect_lattice_at_rest(const SceneDef& scene, std::size_t expected_left_out, const char* what) {
  omp_set_num_threads(2);
  World w(test::compiled(scene));
  const std::vector<std::string> warnings = w.take_warnings();
  if (expected_left_out > 0) {
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find(std::to_string(expected_left_out) + " of the "), std::string::npos) << warnings[0];
  } else {
    EXPECT_TRUE(warnings.empty());
  }
  const Particles& P = w.particles();
  const auto& c = P.core();
  const float rho0 = scene.solver.rest_density, s = scene.solver.particle_spacing;
  // The largest |rho - rho0| / rho0, where, and the range of rho / rho0.
  struct Worst {
    float deviation = 0, lo = 1e30f, hi = 0;
    Vec3 at{0, 0, 0};
  };
  const auto worst = [&] {
    Worst r;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const float ratio = P.f32(c.density)[i] / rho0;
      r.lo = std::min(r.lo, ratio);
      r.hi = std::max(r.hi, ratio);
      if (std::abs(ratio - 1.0f) > r.deviation) r = {std::abs(ratio - 1.0f), r.lo, r.hi, position(P, i)};
    }
    return r;
  };
  const Worst w0 = worst();
  const std::vector<Vec3> start = positions_by_id(P);
  ASSERT_FALSE(w.advance_to(1.0));
  const Worst w1 = worst();
  float moved = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    moved = std::max(moved, length(position(P, i) - start[P.u32(c.id)[i]]));
  }
  const auto show = [](const Worst& r) {
    char text[160];
    std::snprintf(text, sizeof text, "rho/rho0 %.4f..%.4f, worst %.2f%% at (%.3f, %.3f, %.3f)", static_cast<double>(r.lo),
                  static_cast<double>(r.hi), 100.0 * static_cast<double>(r.deviation), static_cast<double>(r.at.x),
                  static_cast<double>(r.at.y), static_cast<double>(r.at.z));
    return std::string(text);
  };
  std::printf("%s: %zu particles; at the start %s; after 1 s %s; drift %.3f spacings\n", what, P.size(),
              show(w0).c_str(), show(w1).c_str(), static_cast<double>(moved / s));
  EXPECT_LT(w0.deviation, 0.02f) << what << ": at the start, " << show(w0);
  EXPECT_LT(w1.deviation, 0.02f) << what << ": after 1 s, " << show(w1);
  EXPECT_LT(moved, 0.1f * s) << what;
}

TEST(Containers, LatticeAtRestInAClosedBoxKeepsItsDensityAtWallsEdgesAndCorners) {
  auto scene = load_scene_file(test::source_path("scenes/lattice_at_rest.json"));
  ASSERT_TRUE(scene) << scene.error().text();
  expect_lattice_at_rest(*scene, 0, "closed box");
}

TEST(Containers, LatticeAtRestAgainstABoxObstacleKeepsItsDensity) {
  // Lattice points at cell centres 0.01, 0.03, ...; the obstacle's faces on
  // the mid-planes 0.16 and 0.24, so its 4 x 4 x 4 points are left out and
  // the lattice's layers are half a spacing from its faces.
  auto scene = load_scene_file(test::source_path("scenes/lattice_at_rest.json"));
  ASSERT_TRUE(scene) << scene.error().text();
  ColliderDef obstacle;
  obstacle.shape.type = ShapeType::box;
  obstacle.shape.center = {0.2f, 0.2f, 0.2f};
  obstacle.shape.size = {0.08f, 0.08f, 0.08f};
  obstacle.material.friction = 0;
  scene->colliders.push_back(obstacle);
  expect_lattice_at_rest(*scene, 64, "closed box with a box obstacle");
}

TEST(Containers, LatticeAtRestInABoxContainerKeepsItsDensity) {
  // The same lattice held by a container box instead of the domain's walls.
  auto scene = load_scene_file(test::source_path("scenes/lattice_at_rest.json"));
  ASSERT_TRUE(scene) << scene.error().text();
  scene->domain.min = {-0.1f, -0.1f, -0.1f};
  scene->domain.max = {0.5f, 0.5f, 0.5f};
  scene->domain.boundary = Boundary::open;
  ColliderDef box;
  box.role = ColliderRole::container;
  box.shape.type = ShapeType::box;
  box.shape.center = {0.2f, 0.2f, 0.2f};
  box.shape.size = {0.4f, 0.4f, 0.4f};
  box.material.friction = 0;
  scene->colliders.push_back(box);
  expect_lattice_at_rest(*scene, 0, "box container");
}

// ---------------------------------------------------------------------------
// Culling: a small collider in a large cloud is tested against a small
// share of the particles.

TEST(Containers, CullingTestsFewParticlesForASmallColliderInALargeCloud) {
  omp_set_num_threads(2);
  World w(test::compiled(test::scene_from(burst_scene(
      R"({"min": [-1, -1, -1], "max": [1, 1, 1], "boundary": "open"})", R"("center": [0, 0, 0], "size": [0.5, 0.5, 0.5])",
      R"([{"shape": {"type": "sphere", "center": [0, 0, 0], "radius": 0.05},
          "motion": {"velocity": [0.5, 0, 0]}}])"))));
  ASSERT_GT(w.particles().size(), 15000u);
  for (int k = 0; k < 20; ++k) {
    ASSERT_FALSE(w.step(w.stable_dt()));
    const Deepest d = deepest(w, 0);
    ASSERT_GE(d.distance, 0.0f) << where(w, d);
  }
  const CullingCount cc = w.culling();
  const double ratio = static_cast<double>(cc.tests) / static_cast<double>(cc.unculled);
  std::printf("culling: %llu distance queries instead of %llu (%.3f)\n", static_cast<unsigned long long>(cc.tests),
              static_cast<unsigned long long>(cc.unculled), ratio);
  EXPECT_GT(cc.tests, 0u);
  EXPECT_LT(ratio, 1.0 / 3.0);
}

// ---------------------------------------------------------------------------
// Motion: keyframes put the collider where they say, held before the
// first and after the last; constant velocities move it steadily.

// The x of a 0.1 m box's centre, from the distance to a point on the x axis
// far to its left: (x_c - 0.05) - (-0.5).
float box_center_x(const World& w, std::size_t c) { return w.collider_distance(c, {-0.5f, 0, 0}) - 0.45f; }

TEST(Containers, KeyframesPlaceTheColliderAndHoldAtTheEnds) {
  World w(test::compiled(test::scene_from(R"({
    "domain": {"min": [-1, -1, -1], "max": [1, 1, 1]},
    "solver": {"particle_spacing": 0.02},
    "colliders": [
      {"shape": {"type": "box", "center": [0, 0, 0], "size": [0.1, 0.1, 0.1]},
       "motion": {"keyframes": [{"time": 0.5, "position": [0, 0, 0]}, {"time": 1.0, "position": [0.2, 0, 0]}]}},
      {"shape": {"type": "box", "center": [0, 0, 0], "size": [0.1, 0.1, 0.1]},
       "motion": {"interpolation": "smooth",
                  "keyframes": [{"time": 0.5, "position": [0, 0, 0]}, {"time": 1.0, "position": [0.2, 0, 0]}]}},
      {"shape": {"type": "box", "center": [0, 0, 0], "size": [0.1, 0.1, 0.1]}, "motion": {"velocity": [0.1, 0, 0]}},
      {"shape": {"type": "box", "center": [0.5, 0, 0], "size": [0.3, 0.02, 0.02]},
       "motion": {"keyframes": [{"time": 0.5}, {"time": 1.0, "rotation": {"axis": [0, 1, 0], "angle": 90}}]}}]
  })")));
  const auto smooth = [](double u) { return u * u * (3 - 2 * u); };
  for (double t : {0.0, 0.25, 0.5, 0.6, 0.75, 0.9, 1.0, 1.5}) {
    ASSERT_FALSE(w.advance_to(t));
    const double u = std::clamp((t - 0.5) / 0.5, 0.0, 1.0);
    EXPECT_NEAR(box_center_x(w, 0), 0.2 * u, 1e-4) << "linear keyframes at t = " << t;
    EXPECT_NEAR(box_center_x(w, 1), 0.2 * smooth(u), 1e-4) << "smooth keyframes at t = " << t;
    EXPECT_NEAR(box_center_x(w, 2), 0.1 * t, 1e-4) << "constant velocity at t = " << t;
    // The bar turns a quarter turn about its centre (0.5, 0, 0): its end
    // along z goes from 0.01 to 0.15 from the pivot.
    if (u == 0.0 || u == 1.0) {
      EXPECT_NEAR(w.collider_distance(3, {0.5f, 0, 0.5f}), u == 0.0 ? 0.49 : 0.35, 1e-4) << "rotating keyframes at t = " << t;
    }
  }
}

// ---------------------------------------------------------------------------
// A burst larger than its container: the particles outside the fluid
// region are left out, and a warning names how many.

TEST(Containers, BurstLargerThanItsContainerLeavesOutWhatLiesOutside) {
  World w(test::compiled(test::scene_from(burst_scene(
      R"({"min": [-0.3, -0.1, -0.3], "max": [0.3, 0.4, 0.3], "boundary": "open"})",
      R"("center": [0, 0.15, 0], "size": [0.3, 0.3, 0.3])",
      R"([{"role": "container", "shape": {"type": "cylinder", "center": [0, 0.15, 0], "radius": 0.1, "height": 0.2}}])"))));
  // The burst's lattice: 15 points a side at 0.02 around the centre.
  std::size_t outside = 0;
  for (int i = 0; i < 15; ++i) {
    for (int j = 0; j < 15; ++j) {
      for (int k = 0; k < 15; ++k) {
        const Vec3 x{0.02f * static_cast<float>(i - 7), 0.15f + 0.02f * static_cast<float>(j - 7),
                     0.02f * static_cast<float>(k - 7)};
        outside += w.collider_distance(0, x) < 0 ? 1 : 0;
      }
    }
  }
  ASSERT_GT(outside, 1000u);
  EXPECT_EQ(w.particles().size(), 3375u - outside);
  const std::vector<std::string> warnings = w.take_warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find(std::to_string(outside) + " of the 3375 particles"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("/colliders/0"), std::string::npos) << warnings[0];
  EXPECT_TRUE(w.take_warnings().empty()) << "warnings are taken once";
  const Deepest d = deepest(w, 0);
  EXPECT_GE(d.distance, 0.0f) << where(w, d);
}

}  // namespace
}  // namespace wisp
