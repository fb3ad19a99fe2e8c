// Property test: scenes drawn at random within the documented ranges
// (docs/reliability.md, "Random scenes") load, and run for a while without a
// crash, a non-finite value, or a particle inside a solid or outside a closed
// domain; a step either succeeds or reports divergence, nothing else, and only
// scenes whose estimate warned that an emitter packs its particles too tightly
// may diverge.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "colliders/collider.h"
#include "wisp/estimate.h"
#include "wisp/presets.h"
#include "wisp/scene_load.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using Json = nlohmann::ordered_json;

class Draw {
 public:
  explicit Draw(uint32_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return uniform(0, 1) < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(integer(0, static_cast<int>(v.size()) - 1))]; }
  Json point_in(const Json& lo, const Json& hi, double inset) {
    Json p = Json::array();
    for (int k = 0; k < 3; ++k) p.push_back(uniform(lo[k].get<double>() + inset, hi[k].get<double>() - inset));
    return p;
  }
  Json direction() {
    Json d = Json::array();
    for (int k = 0; k < 3; ++k) d.push_back(uniform(-1, 1));
    d[1] = d[1].get<double>() + 0.1;  // never all zero
    return d;
  }

 private:
  std::mt19937 rng_;
};

// One scene within the ranges docs/reliability.md gives.
Json random_scene(uint32_t seed) {
  Draw r(seed);
  Json lo = Json::array({-r.uniform(0.15, 0.6), 0.0, -r.uniform(0.15, 0.6)});
  Json hi = Json::array({r.uniform(0.15, 0.6), r.uniform(0.4, 1.5), r.uniform(0.15, 0.6)});
  double smallest = 1e9;
  for (int k = 0; k < 3; ++k) smallest = std::min(smallest, hi[k].get<double>() - lo[k].get<double>());
  const double spacing = smallest / r.uniform(10, 18);

  Json scene;
  scene["name"] = fmt::format("random {}", seed);
  scene["domain"] = {{"min", lo}, {"max", hi}, {"boundary", r.chance(0.6) ? "closed" : "open"},
                     {"friction", r.uniform(0, 1)}, {"restitution", r.uniform(0, 1)}};
  scene["ambient"] = {{"temperature", r.uniform(250, 320)}, {"wind", Json::array({r.uniform(-1, 1), 0, r.uniform(-1, 1)})}};
  Json solver = {{"particle_spacing", spacing},
                 {"smoothing_ratio", r.uniform(1.2, 2.0)},
                 {"viscosity", r.uniform(0, 0.05)},
                 {"vorticity_confinement", r.uniform(0, 1)},
                 {"max_particles", 4000},
                 {"neighbours", r.chance(0.7) ? "exact" : "cell_average"},
                 {"pressure_solver", r.chance(0.7) ? "wcsph" : "dfsph"},
                 {"turbulence", {{"amplitude", r.uniform(0, 1.5)}, {"scale", r.uniform(0.05, 0.5)}}}};
  scene["solver"] = solver;

  std::vector<std::string> presets;
  for (const CompositionPreset& p : composition_presets()) presets.push_back(p.name);
  Json compositions = Json::object();
  const int n_comp = r.integer(1, 3);
  for (int c = 0; c < n_comp; ++c) {
    Json comp = {{"preset", r.pick(presets)}};
    if (r.chance(0.5)) comp["temperature"] = r.uniform(200, 1200);
    compositions[fmt::format("c{}", c)] = comp;
  }
  scene["compositions"] = compositions;

  Json emitters = Json::array();
  const int n_emit = r.integer(1, 3);
  for (int e = 0; e < n_emit; ++e) {
    const bool burst = r.chance(0.4);
    // Now and then a burst that fills a good part of the domain.
    const double size = (burst && r.chance(0.5) ? r.uniform(0.1, 0.3) * smallest : r.uniform(1.5, 4) * spacing);
    Json shape;
    switch (r.integer(0, 3)) {
      case 0: shape = {{"type", "point"}, {"center", r.point_in(lo, hi, size)}}; break;
      case 1: shape = {{"type", "sphere"}, {"center", r.point_in(lo, hi, size)}, {"radius", size}}; break;
      case 2: shape = {{"type", "disc"}, {"center", r.point_in(lo, hi, size)}, {"radius", size}, {"normal", r.direction()}}; break;
      default: shape = {{"type", "box"}, {"center", r.point_in(lo, hi, size)}, {"size", Json::array({2 * size, 2 * size, 2 * size})}};
    }
    Json em = {{"composition", fmt::format("c{}", r.integer(0, n_comp - 1))},
               {"mode", burst ? "burst" : "continuous"},
               {"shape", shape},
               {"velocity", Json::array({r.uniform(-2, 2), r.uniform(-2, 2), r.uniform(-2, 2)})},
               {"velocity_jitter", r.uniform(0, 0.5)},
               {"seed", r.integer(1, 1000)}};
    if (!burst) em["rate"] = r.uniform(100, 3000);
    if (r.chance(0.5)) em["temperature"] = r.uniform(200, 1200);
    emitters.push_back(em);
  }
  scene["emitters"] = emitters;

  Json colliders = Json::array();
  const int n_coll = r.integer(0, 3);
  for (int c = 0; c < n_coll; ++c) {
    Json shape;
    const double size = r.uniform(2, 6) * spacing;
    switch (r.integer(0, 2)) {
      case 0: shape = {{"type", "plane"}, {"point", r.point_in(lo, hi, 0)}, {"normal", r.direction()}}; break;
      case 1: shape = {{"type", "sphere"}, {"center", r.point_in(lo, hi, 0)}, {"radius", size}}; break;
      default: shape = {{"type", "box"}, {"center", r.point_in(lo, hi, 0)},
                        {"size", Json::array({2 * size, r.uniform(0.5, 2) * size, 2 * size})}};
    }
    colliders.push_back({{"shape", shape}, {"friction", r.uniform(0, 1)}, {"restitution", r.uniform(0, 1)}});
  }
  scene["colliders"] = colliders;
  scene["output"] = {{"fps", 30}, {"frames", 1}, {"preview_every", 0}};
  return scene;
}

// What must hold after every step; empty when it does.
std::string broken_invariant(const World& world) {
  const Particles& P = world.particles();
  for (AttrId a = 0; a < P.attributes().size(); ++a) {
    if (P.attributes()[a].type != AttrType::f32) continue;
    const auto col = P.f32(a);
    for (std::size_t i = 0; i < col.size(); ++i) {
      if (!std::isfinite(col[i])) return fmt::format("particle {}'s {} is not finite", i, P.attributes()[a].name);
    }
  }
  const SceneDef& s = world.scene();
  const auto x = P.f32(P.core().x), y = P.f32(P.core().y), z = P.f32(P.core().z);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 p{x[i], y[i], z[i]};
    for (std::size_t c = 0; c < s.colliders.size(); ++c) {
      if (s.colliders[c].material.porosity > 0) continue;  // particles may be inside a porous wall
      const float d = world.collider_distance(c, p);
      if (d < 0) return fmt::format("particle {} is {} m inside collider {}", i, -d, c);
    }
    if (s.domain.boundary == Boundary::closed) {
      if (p.x < s.domain.min.x || p.y < s.domain.min.y || p.z < s.domain.min.z || p.x > s.domain.max.x ||
          p.y > s.domain.max.y || p.z > s.domain.max.z) {
        return fmt::format("particle {} is outside the closed domain", i);
      }
    }
  }
  return {};
}

TEST(RandomScenes, RunWithoutCrashNonFiniteStateOrParticlesInSolids) {
  constexpr int kScenes = 100;
  constexpr int kSteps = 100;
  int diverged = 0, ran = 0;
  std::size_t most = 0;
  for (uint32_t seed = 1; seed <= kScenes; ++seed) {
    const Json j = random_scene(seed);
    auto scene = parse_scene(j.dump(), fmt::format("random scene {}", seed));
    ASSERT_TRUE(scene) << scene.error().text() << "\n" << j.dump(2);
    auto compiled = compile_scene(*scene);
    ASSERT_TRUE(compiled) << compiled.error().text() << "\n" << j.dump(2);
    World world(*compiled);
    ASSERT_EQ(broken_invariant(world), "") << "at the start of scene " << seed << "\n" << j.dump(2);
    for (int step = 0; step < kSteps; ++step) {
      Status s = world.step(world.stable_dt());
      if (s) {
        ASSERT_EQ(s->kind, Error::Kind::diverged) << s->text();
        std::printf("scene %u diverged at step %d: %s\n", seed, step + 1, s->text().c_str());
        // Only a scene its estimate warned of may blow up.
        bool warned = false;
        for (const std::string& w : estimate(*scene).warnings) warned |= w.find("tighter") != std::string::npos;
        EXPECT_TRUE(warned) << "scene " << seed << " diverged with no warning beforehand\n" << j.dump(2);
        ++diverged;
        break;
      }
      const std::string why = broken_invariant(world);
      ASSERT_EQ(why, "") << "scene " << seed << ", step " << step + 1 << "\n" << j.dump(2);
    }
    most = std::max(most, world.particles().size());
    ++ran;
  }
  std::printf("%d random scenes, %d reported divergence, up to %zu particles\n", ran, diverged, most);
  EXPECT_EQ(ran, kScenes);
}

}  // namespace
}  // namespace wisp
