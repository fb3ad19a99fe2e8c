// Colliders: signed distances, contact response, and smoke kept out of solids.
#include <gtest/gtest.h>

#include "colliders/collider.h"
#include "colliders/solid.h"
#include "support.h"
#include "wisp/world.h"

namespace wisp {
namespace {

ShapeDef box(Vec3 c, Vec3 size) {
  ShapeDef s;
  s.type = ShapeType::box;
  s.center = c;
  s.size = size;
  return s;
}

float signed_distance(const ShapeDef& s, Vec3 p) { return Solid::build_analytic(s).distance(p); }
Vec3 outward_normal(const ShapeDef& s, Vec3 p) { return Solid::build_analytic(s).normal(p, 1e-4f); }

TEST(Colliders, SignedDistances) {
  const ShapeDef b = box({0, 0, 0}, {2, 2, 2});
  EXPECT_FLOAT_EQ(signed_distance(b, {3, 0, 0}), 2.0f);
  EXPECT_FLOAT_EQ(signed_distance(b, {0, 0.5f, 0}), -0.5f);
  EXPECT_NEAR(signed_distance(b, {2, 2, 0}), std::sqrt(2.0f), 1e-6f);
  ShapeDef sphere;
  sphere.type = ShapeType::sphere;
  sphere.center = {1, 0, 0};
  sphere.radius = 0.5f;
  EXPECT_FLOAT_EQ(signed_distance(sphere, {1, 2, 0}), 1.5f);
  EXPECT_FLOAT_EQ(signed_distance(sphere, {1, 0, 0}), -0.5f);
  ShapeDef plane;
  plane.type = ShapeType::plane;
  plane.center = {0, 1, 0};
  plane.normal = {0, 1, 0};
  EXPECT_FLOAT_EQ(signed_distance(plane, {5, 3, 2}), 2.0f);
  EXPECT_FLOAT_EQ(signed_distance(plane, {5, 0.5f, 2}), -0.5f);
  // Normals point out of the solid.
  const Vec3 n = outward_normal(b, {0, 0.9f, 0.1f});
  EXPECT_NEAR(n.y, 1.0f, 1e-3f);
  EXPECT_NEAR(outward_normal(sphere, {1, 0, 2}).z, 1.0f, 1e-6f);
}

TEST(Colliders, ContactResponse) {
  const Vec3 n{0, 1, 0};
  // Restitution keeps that fraction of the normal speed, reversed.
  Vec3 v = contact_velocity({0, -2, 0}, n, 0.0f, 0.5f);
  EXPECT_FLOAT_EQ(v.y, 1.0f);
  // No friction: the tangential part is kept.
  v = contact_velocity({3, -1, 0}, n, 0.0f, 0.0f);
  EXPECT_FLOAT_EQ(v.x, 3.0f);
  EXPECT_FLOAT_EQ(v.y, 0.0f);
  // Coulomb friction: tangential speed drops by mu * normal speed change, not below 0.
  v = contact_velocity({3, -1, 0}, n, 0.5f, 0.0f);
  EXPECT_FLOAT_EQ(v.x, 2.5f);
  v = contact_velocity({0.2f, -1, 0}, n, 1.0f, 0.0f);
  EXPECT_FLOAT_EQ(v.x, 0.0f);
  // Separating particles are left alone.
  v = contact_velocity({1, 2, 3}, n, 1.0f, 0.0f);
  EXPECT_EQ(v, (Vec3{1, 2, 3}));
}

TEST(Colliders, FallingColdSmokeStaysOutOfABoxAndSpreadsOnIt) {
  // Cold, heavy smoke poured onto a box: none of it may end up inside, and
  // it spreads sideways over the top.
  World w(test::compiled(test::scene_from(R"({
    "domain": {"min": [-1, -1, -1], "max": [1, 1, 1], "boundary": "open"},
    "solver": {"particle_spacing": 0.02, "turbulence": {"amplitude": 0}, "drag": 0.2},
    "emitters": [{"shape": {"type": "disc", "center": [0, 0.5, 0], "radius": 0.05, "normal": [0, 1, 0]},
                  "rate": 2000, "velocity": [0, -1, 0], "temperature": 200, "lifetime": 10, "stop": 0.5}],
    "colliders": [{"shape": {"type": "box", "center": [0, 0, 0], "size": [0.6, 0.2, 0.6]}, "friction": 0.2}]
  })")));
  ASSERT_FALSE(w.advance_to(1.0));
  const auto& P = w.particles();
  const auto& c = P.core();
  ASSERT_GT(P.size(), 500u);
  const ShapeDef b = box({0, 0, 0}, {0.6f, 0.2f, 0.6f});
  float widest = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 x{P.f32(c.x)[i], P.f32(c.y)[i], P.f32(c.z)[i]};
    ASSERT_GE(signed_distance(b, x), 0.0f) << "particle inside the solid at " << x.x << " " << x.y << " " << x.z;
    if (x.y < 0.2f) widest = std::max(widest, std::sqrt(x.x * x.x + x.z * x.z));
  }
  EXPECT_GT(widest, 0.1f) << "smoke should spread over the top of the box";
}

}  // namespace
}  // namespace wisp
