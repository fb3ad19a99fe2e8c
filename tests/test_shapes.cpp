// Collider shapes: closed-form signed distances of every primitive, their
// poses, the combinations, bounds and normals; and the quaternions that
// orient them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "colliders/solid.h"
#include "wisp/quat.h"

namespace wisp {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
// Shapes here are about 1 m across, so this is 1e-5 relative to their size.
constexpr float kTol = 1e-5f;

ShapeDef primitive(ShapeType type) {
  ShapeDef s;
  s.type = type;
  return s;
}

ShapeDef sphere(Vec3 c, float r) {
  ShapeDef s = primitive(ShapeType::sphere);
  s.center = c;
  s.radius = r;
  return s;
}

ShapeDef box(Vec3 size) {
  ShapeDef s = primitive(ShapeType::box);
  s.size = size;
  return s;
}

ShapeDef cylinder(float r, float h, bool capped, float thickness = 0) {
  ShapeDef s = primitive(ShapeType::cylinder);
  s.radius = r;
  s.height = h;
  s.capped = capped;
  s.thickness = thickness;
  return s;
}

ShapeDef capsule(float r, float h) {
  ShapeDef s = primitive(ShapeType::capsule);
  s.radius = r;
  s.height = h;
  return s;
}

ShapeDef cone(float r, float top, float h) {
  ShapeDef s = primitive(ShapeType::cone);
  s.radius = r;
  s.top_radius = top;
  s.height = h;
  return s;
}

ShapeDef torus(float ring, float tube) {
  ShapeDef s = primitive(ShapeType::torus);
  s.radius = ring;
  s.tube_radius = tube;
  return s;
}

ShapeDef plane(Vec3 point, Vec3 normal) {
  ShapeDef s = primitive(ShapeType::plane);
  s.center = point;
  s.normal = normalized(normal);
  return s;
}

ShapeDef combine(ShapeType type, std::vector<ShapeDef> children) {
  ShapeDef s = primitive(type);
  s.children = std::move(children);
  return s;
}

ShapeDef shell(ShapeDef child, float thickness, const std::string& open) {
  ShapeDef s = combine(ShapeType::shell, {std::move(child)});
  s.thickness = thickness;
  s.open = open;
  return s;
}

float dist(const ShapeDef& s, Vec3 p) { return Solid::build_analytic(s).distance(p); }

void expect_vec_near(Vec3 a, Vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// q and -q are the same rotation, so compare what they do to the axes.
void expect_same_rotation(Quat a, Quat b, float tol) {
  for (Vec3 v : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) expect_vec_near(rotate(a, v), rotate(b, v), tol);
}

// --- Quaternions -----------------------------------------------------------

TEST(Quat, AxisAngleRotatesRightHanded) {
  expect_vec_near(rotate(quat_from_axis_angle({0, 0, 1}, 90), {1, 0, 0}), {0, 1, 0}, kTol);
  expect_vec_near(rotate(quat_from_axis_angle({0, 0, 7}, 90), {1, 0, 0}), {0, 1, 0}, kTol);  // axis length ignored
  expect_vec_near(rotate(quat_from_axis_angle({1, 0, 0}, 90), {0, 1, 0}), {0, 0, 1}, kTol);
  expect_vec_near(rotate(quat_from_axis_angle({0, 1, 0}, 90), {0, 0, 1}), {1, 0, 0}, kTol);
  // A third of a turn about the diagonal cycles the axes x -> y -> z.
  expect_vec_near(rotate(quat_from_axis_angle({1, 1, 1}, 120), {1, 0, 0}), {0, 1, 0}, kTol);
  // A rotation keeps lengths and the axis itself.
  const Quat q = quat_from_axis_angle({0.3f, -0.5f, 0.8f}, 73);
  EXPECT_NEAR(length(rotate(q, {1, 2, 3})), length(Vec3{1, 2, 3}), kTol * 4);
  expect_vec_near(rotate(q, {0.3f, -0.5f, 0.8f}), {0.3f, -0.5f, 0.8f}, kTol);
  // The conjugate undoes it; the product is "a after b".
  expect_vec_near(rotate(conjugate(q), rotate(q, {1, 2, 3})), {1, 2, 3}, kTol * 4);
  const Quat a = quat_from_axis_angle({1, 0, 0}, 90), b = quat_from_axis_angle({0, 0, 1}, 90);
  expect_vec_near(rotate(a * b, {1, 0, 0}), rotate(a, rotate(b, {1, 0, 0})), kTol);
  expect_vec_near(rotate(a * b, {1, 0, 0}), {0, 0, 1}, kTol);
  const Quat n = normalized(Quat{2, 0, 0, 0});
  EXPECT_EQ(n, (Quat{1, 0, 0, 0}));
}

TEST(Quat, EulerAppliesFixedXThenYThenZ) {
  // x by 90 takes y to z, then y by 90 takes z to x. The other order would
  // leave y where it is and then take it to z.
  expect_vec_near(rotate(quat_from_euler({90, 90, 0}), {0, 1, 0}), {1, 0, 0}, kTol);
  // y by 90 takes x to -z, then z by 90 leaves it.
  expect_vec_near(rotate(quat_from_euler({0, 90, 90}), {1, 0, 0}), {0, 0, -1}, kTol);
  const Vec3 deg{30, 40, 50};
  const Quat qx = quat_from_axis_angle({1, 0, 0}, deg.x);
  const Quat qy = quat_from_axis_angle({0, 1, 0}, deg.y);
  const Quat qz = quat_from_axis_angle({0, 0, 1}, deg.z);
  const Vec3 v{0.2f, -0.7f, 0.4f};
  expect_vec_near(rotate(quat_from_euler(deg), v), rotate(qz, rotate(qy, rotate(qx, v))), kTol);
  expect_same_rotation(quat_from_euler(deg), qz * qy * qx, kTol);
}

TEST(Quat, SlerpEndpointsMidpointAndShorterArc) {
  const Quat a = quat_from_axis_angle({0, 0, 1}, 10);
  const Quat b = quat_from_axis_angle({0, 0, 1}, 100);
  expect_same_rotation(slerp(a, b, 0), a, kTol);
  expect_same_rotation(slerp(a, b, 1), b, kTol);
  expect_same_rotation(slerp(a, b, 0.5f), quat_from_axis_angle({0, 0, 1}, 55), kTol);
  expect_same_rotation(slerp(a, b, 0.25f), quat_from_axis_angle({0, 0, 1}, 32.5f), kTol);
  // -b is b; the shorter arc from a still passes through 55 degrees, not 235.
  const Quat minus_b{-b.w, -b.x, -b.y, -b.z};
  expect_same_rotation(slerp(a, minus_b, 0.5f), quat_from_axis_angle({0, 0, 1}, 55), kTol);
  // 10 -> 350 degrees is 20 degrees the short way, through 0.
  expect_same_rotation(slerp(a, quat_from_axis_angle({0, 0, 1}, 350), 0.5f), Quat{}, kTol);
  // Nearly parallel: the blend is still a unit quaternion between the two.
  const Quat c = quat_from_axis_angle({0, 0, 1}, 10.01f);
  const Quat m = slerp(a, c, 0.5f);
  EXPECT_NEAR(m.w * m.w + m.x * m.x + m.y * m.y + m.z * m.z, 1.0f, kTol);
  expect_same_rotation(m, quat_from_axis_angle({0, 0, 1}, 10.005f), kTol);
}

TEST(Quat, RotationVectorRoundTrip) {
  EXPECT_EQ(rotation_vector(Quat{}), (Vec3{0, 0, 0}));
  expect_vec_near(rotation_vector(quat_from_axis_angle({0, 2, 0}, 90)), {0, kPi / 2, 0}, kTol);
  // 270 degrees one way is 90 the other: the angle stays in [0, pi].
  expect_vec_near(rotation_vector(quat_from_axis_angle({0, 0, 1}, 270)), {0, 0, -kPi / 2}, kTol);
  // At half a turn either direction of the axis is right.
  const Vec3 half_turn = rotation_vector(quat_from_axis_angle({1, 0, 0}, 180));
  EXPECT_NEAR(std::abs(half_turn.x), kPi, kTol * 4);
  EXPECT_NEAR(length(half_turn), kPi, kTol * 4);
  // A tiny rotation keeps its axis and size.
  expect_vec_near(rotation_vector(quat_from_axis_angle({0, 1, 0}, 1e-4f)), {0, 1e-4f * kPi / 180, 0}, 1e-9f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    const Vec3 axis = normalized(Vec3{u(rng), u(rng), u(rng)});
    const float deg = 179.0f * (u(rng) + 1) / 2;
    const Vec3 rv = rotation_vector(quat_from_axis_angle(axis, deg));
    EXPECT_NEAR(length(rv), deg * kPi / 180, kTol * 10);
    expect_same_rotation(quat_from_axis_angle(rv, length(rv) * 180 / kPi), quat_from_axis_angle(axis, deg), kTol * 10);
  }
}

// --- Primitives --------------------------------------------------------------

TEST(Shapes, Sphere) {
  const ShapeDef s = sphere({0, 0, 0}, 0.5f);
  EXPECT_NEAR(dist(s, {0, 0, 0}), -0.5f, kTol);
  EXPECT_NEAR(dist(s, {0.1f, 0, 0}), -0.4f, kTol);
  EXPECT_NEAR(dist(s, {2, 0, 0}), 1.5f, kTol);
  EXPECT_NEAR(dist(s, {0.3f, 0.4f, 0}), 0.0f, kTol);  // on the surface
  EXPECT_NEAR(dist(s, {0, -1, 1}), std::sqrt(2.0f) - 0.5f, kTol);
}

TEST(Shapes, BoxFaceEdgeCorner) {
  const ShapeDef b = box({2, 4, 6});  // half extents 1, 2, 3
  EXPECT_NEAR(dist(b, {3, 0, 0}), 2.0f, kTol);                   // face
  EXPECT_NEAR(dist(b, {0, -2.5f, 0}), 0.5f, kTol);
  EXPECT_NEAR(dist(b, {2, 3, 0}), std::sqrt(2.0f), kTol);        // edge
  EXPECT_NEAR(dist(b, {2, 3, 4}), std::sqrt(3.0f), kTol);        // corner
  EXPECT_NEAR(dist(b, {-2, -4, 5}), 3.0f, kTol);                 // corner, 1-2-2 triangle
  EXPECT_NEAR(dist(b, {1, 0.5f, -1}), 0.0f, kTol);               // on a face
  EXPECT_NEAR(dist(b, {0.5f, 0, 0}), -0.5f, kTol);               // inside, nearest face x
  EXPECT_NEAR(dist(b, {0, 1.5f, 0}), -0.5f, kTol);
  EXPECT_NEAR(dist(b, {0, 0, 0}), -1.0f, kTol);
}

TEST(Shapes, CappedCylinderSideCapRim) {
  const ShapeDef c = cylinder(1, 2, true);
  EXPECT_NEAR(dist(c, {3, 0, 0}), 2.0f, kTol);                   // side
  EXPECT_NEAR(dist(c, {0, 0.5f, -2}), 1.0f, kTol);
  EXPECT_NEAR(dist(c, {0.6f, 0.8f, 0}), -0.2f, kTol);           // inside, nearer the cap than the side
  EXPECT_NEAR(dist(c, {0, 3, 0}), 2.0f, kTol);                   // cap
  EXPECT_NEAR(dist(c, {0.5f, -1.5f, 0}), 0.5f, kTol);
  EXPECT_NEAR(dist(c, {2, 2, 0}), std::sqrt(2.0f), kTol);        // rim
  EXPECT_NEAR(dist(c, {1.2f, 1.6f, 1.6f}), std::sqrt(1 + 0.36f), kTol);  // rim, radius 2
  EXPECT_NEAR(dist(c, {1, 0.5f, 0}), 0.0f, kTol);                // on the side
  EXPECT_NEAR(dist(c, {0, 0, 0}), -1.0f, kTol);
  EXPECT_NEAR(dist(c, {0.8f, 0, 0}), -0.2f, kTol);
  EXPECT_NEAR(dist(c, {0, 0.9f, 0}), -0.1f, kTol);
}

TEST(Shapes, OpenTubeBoreAndWall) {
  const ShapeDef t = cylinder(1, 2, false, 0.2f);  // wall between radius 0.8 and 1
  EXPECT_NEAR(dist(t, {0, 0, 0}), 0.8f, kTol);     // bore: fluid, 0.8 from the inner wall
  EXPECT_NEAR(dist(t, {0, 0.9f, 0.5f}), 0.3f, kTol);
  // On the axis past the end the nearest point is the inner rim; the tube
  // gives the height term alone, a lower bound.
  EXPECT_NEAR(dist(t, {0, 5, 0}), 4.0f, kTol);
  EXPECT_LE(dist(t, {0, 5, 0}), std::sqrt(0.64f + 16.0f));
  EXPECT_NEAR(dist(t, {0.9f, 0, 0}), -0.1f, kTol);  // middle of the wall
  EXPECT_NEAR(dist(t, {0, 0.5f, -0.85f}), -0.05f, kTol);
  EXPECT_NEAR(dist(t, {0.8f, 0, 0}), 0.0f, kTol);   // inner surface
  EXPECT_NEAR(dist(t, {1, 0, 0}), 0.0f, kTol);      // outer surface
  EXPECT_NEAR(dist(t, {2, 0, 0}), 1.0f, kTol);      // outside
  EXPECT_NEAR(dist(t, {0.9f, 1.5f, 0}), 0.5f, kTol);  // straight above the wall
}

TEST(Shapes, CapsuleAxisAndSideways) {
  const ShapeDef c = capsule(0.5f, 2);  // segment y in [-1, 1]
  EXPECT_NEAR(dist(c, {0, 3, 0}), 1.5f, kTol);   // along the axis
  EXPECT_NEAR(dist(c, {0, -2, 0}), 0.5f, kTol);
  EXPECT_NEAR(dist(c, {0, 1.5f, 0}), 0.0f, kTol);  // tip
  EXPECT_NEAR(dist(c, {2, 0, 0}), 1.5f, kTol);   // sideways
  EXPECT_NEAR(dist(c, {0, 0.7f, -2}), 1.5f, kTol);
  EXPECT_NEAR(dist(c, {1, 2, 0}), std::sqrt(2.0f) - 0.5f, kTol);  // past the end, off axis
  EXPECT_NEAR(dist(c, {0, 0, 0}), -0.5f, kTol);
  EXPECT_NEAR(dist(c, {0, 1.2f, 0}), -0.3f, kTol);
}

TEST(Shapes, ConeApexBaseSlant) {
  // Base radius 1 at y = -1, apex at y = 1. In the (radius, y) half-plane the
  // slant side is the line 2 r + y = 1, of unit normal (2, 1) / sqrt(5).
  const ShapeDef c = cone(1, 0, 2);
  const float s5 = std::sqrt(5.0f);
  EXPECT_NEAR(dist(c, {0, 1, 0}), 0.0f, kTol);    // apex
  EXPECT_NEAR(dist(c, {0, 2, 0}), 1.0f, kTol);    // above the apex: nearest is the apex
  EXPECT_NEAR(dist(c, {0, -1, 0}), 0.0f, kTol);   // base centre
  EXPECT_NEAR(dist(c, {0, -2, 0}), 1.0f, kTol);   // below the base
  EXPECT_NEAR(dist(c, {0.5f, -1.5f, 0.2f}), 0.5f, kTol);
  EXPECT_NEAR(dist(c, {2, -2, 0}), std::sqrt(2.0f), kTol);  // past the base rim
  // Slant: (1, 0.5) is (2 + 0.5 - 1) / sqrt(5) out, its foot (0.4, 0.2) on the side.
  EXPECT_NEAR(dist(c, {1, 0.5f, 0}), 1.5f / s5, kTol);
  EXPECT_NEAR(dist(c, {0.6f, 0.5f, -0.8f}), 1.5f / s5, kTol);  // the same radius, turned
  EXPECT_NEAR(dist(c, {0.5f, 0, 0}), 0.0f, kTol);              // on the side
  // Inside: the side (1 / sqrt(5)) is nearer than the base (1).
  EXPECT_NEAR(dist(c, {0, 0, 0}), -1.0f / s5, kTol);
  // Inside near the base: the base (0.1) is nearer than the side.
  EXPECT_NEAR(dist(c, {0, -0.9f, 0}), -0.1f, kTol);
}

TEST(Shapes, FrustumCapsAndSlant) {
  // Base radius 1 at y = -1, top radius 0.5 at y = 1: side 2 r + 0.5 y = 1.5.
  const ShapeDef c = cone(1, 0.5f, 2);
  const float n = std::sqrt(4.25f);
  EXPECT_NEAR(dist(c, {0, 2, 0}), 1.0f, kTol);        // above the top cap
  EXPECT_NEAR(dist(c, {0.25f, 1.5f, 0}), 0.5f, kTol);
  EXPECT_NEAR(dist(c, {0, -1.25f, 0.5f}), 0.25f, kTol);  // below the base
  EXPECT_NEAR(dist(c, {1.5f, 0, 0}), 1.5f / n, kTol);   // slant, foot (0.79, -0.18)
  EXPECT_NEAR(dist(c, {1, 2, 0}), std::sqrt(0.25f + 1), kTol);  // past the top rim
  EXPECT_NEAR(dist(c, {0, 0.95f, 0}), -0.05f, kTol);    // just below the top
  EXPECT_NEAR(dist(c, {0.75f, 0, 0}), 0.0f, kTol);      // on the side at mid-height
}

TEST(Shapes, TorusRingAndAxis) {
  const ShapeDef t = torus(1, 0.25f);
  EXPECT_NEAR(dist(t, {1, 0, 0}), -0.25f, kTol);  // centre of the tube
  EXPECT_NEAR(dist(t, {0, 0, -1}), -0.25f, kTol);
  EXPECT_NEAR(dist(t, {0.6f, 0, 0.8f}), -0.25f, kTol);
  EXPECT_NEAR(dist(t, {0, 0, 0}), 0.75f, kTol);   // centre of the ring: sqrt(R^2) - r
  EXPECT_NEAR(dist(t, {0, 2, 0}), std::sqrt(5.0f) - 0.25f, kTol);  // on the axis: sqrt(R^2 + y^2) - r
  EXPECT_NEAR(dist(t, {2, 0, 0}), 0.75f, kTol);
  EXPECT_NEAR(dist(t, {1, 0.25f, 0}), 0.0f, kTol);  // top of the tube
  EXPECT_NEAR(dist(t, {1, 0.1f, 0}), -0.15f, kTol);
}

TEST(Shapes, Plane) {
  const ShapeDef p = plane({0, 1, 0}, {0, 1, 0});
  EXPECT_NEAR(dist(p, {5, 3, 2}), 2.0f, kTol);
  EXPECT_NEAR(dist(p, {5, 0.5f, 2}), -0.5f, kTol);
  const ShapeDef tilted = plane({0, 0, 0}, {1, 1, 0});
  EXPECT_NEAR(dist(tilted, {1, 1, 7}), std::sqrt(2.0f), kTol);
  EXPECT_NEAR(dist(tilted, {1, -1, 0}), 0.0f, kTol);
  EXPECT_NEAR(dist(tilted, {-1, 0, 0}), -1 / std::sqrt(2.0f), kTol);
}

// --- Poses -------------------------------------------------------------------

TEST(Shapes, TranslatedRotatedScaled) {
  EXPECT_NEAR(dist(sphere({1, 2, 3}, 0.5f), {1, 2, 3}), -0.5f, kTol);
  EXPECT_NEAR(dist(sphere({1, 2, 3}, 0.5f), {1, 2, 5}), 1.5f, kTol);
  // Box half extents (1, 2, 3) turned 90 degrees about z: its x along world y.
  ShapeDef b = box({2, 4, 6});
  b.rotation = quat_from_axis_angle({0, 0, 1}, 90);
  EXPECT_NEAR(dist(b, {3, 0, 0}), 1.0f, kTol);
  EXPECT_NEAR(dist(b, {0, 3, 0}), 2.0f, kTol);
  EXPECT_NEAR(dist(b, {0, 0, 4}), 1.0f, kTol);
  // A cylinder (radius 0.5, height 4) turned by Euler angles: x 90 lays its
  // axis along z; x 90 then y 90 along x.
  ShapeDef c = cylinder(0.5f, 4, true);
  c.rotation = quat_from_euler({90, 0, 0});
  EXPECT_NEAR(dist(c, {0, 0, 3}), 1.0f, kTol);
  EXPECT_NEAR(dist(c, {0, 3, 0}), 2.5f, kTol);
  EXPECT_NEAR(dist(c, {3, 0, 0}), 2.5f, kTol);
  c.rotation = quat_from_euler({90, 90, 0});
  c.center = {1, 0, 0};
  EXPECT_NEAR(dist(c, {4, 0, 0}), 1.0f, kTol);
  EXPECT_NEAR(dist(c, {1, 0, 3}), 2.5f, kTol);
  // Scale multiplies every distance.
  ShapeDef s = sphere({0, 0, 0}, 0.5f);
  s.scale = 2;
  EXPECT_NEAR(dist(s, {3, 0, 0}), 2.0f, kTol);
  EXPECT_NEAR(dist(s, {0, 0, 0}), -1.0f, kTol);
  ShapeDef t = torus(1, 0.25f);
  const Solid plain = Solid::build_analytic(t);
  t.scale = 3;
  t.center = {0.5f, -1, 2};
  t.rotation = quat_from_axis_angle({1, 2, 3}, 40);
  const Solid posed = Solid::build_analytic(t);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-6, 6);
  for (int i = 0; i < 100; ++i) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const Vec3 local = rotate(conjugate(t.rotation), p - t.center) / 3.0f;
    EXPECT_NEAR(posed.distance(p), 3.0f * plain.distance(local), 1e-4f);
  }
}

TEST(Shapes, ChildrenArePlacedInTheirParentsFrame) {
  // Parent at (1, 0, 0) turned 90 degrees about z and scaled 2: a child at
  // (1, 0, 0) in it lands at (1, 0, 0) + 2 * (0, 1, 0), radius doubled.
  ShapeDef u = combine(ShapeType::csg_union, {sphere({1, 0, 0}, 0.25f)});
  u.center = {1, 0, 0};
  u.rotation = quat_from_axis_angle({0, 0, 1}, 90);
  u.scale = 2;
  EXPECT_NEAR(dist(u, {1, 2, 0}), -0.5f, kTol);
  EXPECT_NEAR(dist(u, {1, 3, 0}), 0.5f, kTol);
  EXPECT_NEAR(dist(u, {1, 2, -1.5f}), 1.0f, kTol);
  const Aabb b = Solid::build_analytic(u).bounds();
  expect_vec_near(b.lo, {0.5f, 1.5f, -0.5f}, kTol);
  expect_vec_near(b.hi, {1.5f, 2.5f, 0.5f}, kTol);
}

// --- Combinations ------------------------------------------------------------

TEST(Shapes, UnionIntersectionDifferenceOfTwoSpheres) {
  const ShapeDef a = sphere({-0.5f, 0, 0}, 1), b = sphere({0.5f, 0, 0}, 1);
  const ShapeDef u = combine(ShapeType::csg_union, {a, b});
  EXPECT_NEAR(dist(u, {0, 0, 0}), -0.5f, kTol);
  EXPECT_NEAR(dist(u, {3, 0, 0}), 1.5f, kTol);
  EXPECT_NEAR(dist(u, {-1.5f, 0, 0}), 0.0f, kTol);
  EXPECT_NEAR(dist(u, {0, 2, 0}), std::sqrt(4.25f) - 1, kTol);
  const ShapeDef i = combine(ShapeType::csg_intersection, {a, b});
  EXPECT_NEAR(dist(i, {0, 0, 0}), -0.5f, kTol);
  EXPECT_NEAR(dist(i, {1.2f, 0, 0}), 0.7f, kTol);   // outside a, inside b
  EXPECT_NEAR(dist(i, {0, std::sqrt(0.75f), 0}), 0.0f, kTol);  // the lens's rim
  // a less b: the hollow of b bites into a.
  const ShapeDef d = combine(ShapeType::csg_difference, {a, b});
  EXPECT_NEAR(dist(d, {-1, 0, 0}), -0.5f, kTol);
  EXPECT_NEAR(dist(d, {0, 0, 0}), 0.5f, kTol);
  EXPECT_NEAR(dist(d, {0.5f, 0, 0}), 1.0f, kTol);  // b's centre: 1 from b's surface inside a
  EXPECT_NEAR(dist(d, {-0.5f, 0, 0}), 0.0f, kTol);  // b's surface
  // Each later child is taken away.
  const ShapeDef d3 = combine(ShapeType::csg_difference, {a, b, sphere({-1.25f, 0, 0}, 0.25f)});
  EXPECT_NEAR(dist(d3, {-1.25f, 0, 0}), 0.25f, kTol);
  EXPECT_NEAR(dist(d3, {-0.75f, 0, 0}), -0.25f, kTol);
}

TEST(Shapes, ShellOfSphere) {
  const ShapeDef s = shell(sphere({0, 0, 0}, 1), 0.2f, "");
  EXPECT_NEAR(dist(s, {0, 0, 0}), 0.8f, kTol);   // the hollow is fluid
  EXPECT_NEAR(dist(s, {0.9f, 0, 0}), -0.1f, kTol);  // middle of the wall
  EXPECT_NEAR(dist(s, {0, -0.8f, 0}), 0.0f, kTol);  // inner surface
  EXPECT_NEAR(dist(s, {0, 0, 1}), 0.0f, kTol);      // outer surface
  EXPECT_NEAR(dist(s, {2, 0, 0}), 1.0f, kTol);
}

TEST(Shapes, ShellOfCappedCylinderOpenAtTopIsACup) {
  const ShapeDef cup = shell(cylinder(1, 2, true), 0.2f, "+y");
  EXPECT_GT(dist(cup, {0, 0.95f, 0}), 0.0f);       // just below the top, on the axis: open
  EXPECT_GT(dist(cup, {0, 1.5f, 0}), 0.0f);
  EXPECT_NEAR(dist(cup, {0, 0, 0}), 0.8f, kTol);    // inside the cup
  EXPECT_NEAR(dist(cup, {0, -0.9f, 0}), -0.1f, kTol);  // the bottom wall
  EXPECT_NEAR(dist(cup, {0.5f, -0.95f, 0}), -0.05f, kTol);
  EXPECT_NEAR(dist(cup, {0, -1.5f, 0}), 0.5f, kTol);   // below the bottom
  EXPECT_NEAR(dist(cup, {0.9f, 0, 0}), -0.1f, kTol);   // side wall
  EXPECT_NEAR(dist(cup, {0, 0.5f, -0.95f}), -0.05f, kTol);
  // Closed, the same shell has a lid.
  const ShapeDef closed = shell(cylinder(1, 2, true), 0.2f, "");
  EXPECT_LT(dist(closed, {0, 0.95f, 0}), 0.0f);
  // Open at the bottom instead.
  const ShapeDef upside_down = shell(cylinder(1, 2, true), 0.2f, "-y");
  EXPECT_GT(dist(upside_down, {0, -0.95f, 0}), 0.0f);
  EXPECT_LT(dist(upside_down, {0, 0.9f, 0}), 0.0f);
}

TEST(Shapes, ShellOpenSideUsesTheChildsPosedBounds) {
  // The cylinder's axis turned onto x: "+x" opens its end at x = +1.
  ShapeDef c = cylinder(1, 2, true);
  c.rotation = quat_from_axis_angle({0, 0, 1}, 90);
  const ShapeDef s = shell(c, 0.2f, "+x");
  EXPECT_GT(dist(s, {0.95f, 0, 0}), 0.0f);
  EXPECT_LT(dist(s, {-0.9f, 0, 0}), 0.0f);
  EXPECT_LT(dist(s, {0, 0.9f, 0}), 0.0f);
  // A box open at -z.
  const ShapeDef b = shell(box({2, 2, 2}), 0.2f, "-z");
  EXPECT_GT(dist(b, {0, 0, -0.95f}), 0.0f);
  EXPECT_NEAR(dist(b, {0, 0, 0.9f}), -0.1f, kTol);
  EXPECT_NEAR(dist(b, {0, 0.9f, 0}), -0.1f, kTol);
}

// --- Bounds and normals --------------------------------------------------------

TEST(Shapes, Bounds) {
  Aabb b = Solid::build_analytic(sphere({1, 2, 3}, 0.5f)).bounds();
  expect_vec_near(b.lo, {0.5f, 1.5f, 2.5f}, kTol);
  expect_vec_near(b.hi, {1.5f, 2.5f, 3.5f}, kTol);
  ShapeDef r = box({2, 4, 6});
  r.rotation = quat_from_axis_angle({0, 0, 1}, 90);
  b = Solid::build_analytic(r).bounds();
  expect_vec_near(b.lo, {-2, -1, -3}, kTol);
  expect_vec_near(b.hi, {2, 1, 3}, kTol);
  ShapeDef cube = box({2, 2, 2});
  cube.rotation = quat_from_axis_angle({0, 1, 0}, 45);
  cube.scale = 2;
  b = Solid::build_analytic(cube).bounds();
  expect_vec_near(b.hi, {2 * std::sqrt(2.0f), 2, 2 * std::sqrt(2.0f)}, kTol * 4);
  b = Solid::build_analytic(capsule(0.5f, 2)).bounds();
  expect_vec_near(b.lo, {-0.5f, -1.5f, -0.5f}, kTol);
  b = Solid::build_analytic(torus(1, 0.25f)).bounds();
  expect_vec_near(b.hi, {1.25f, 0.25f, 1.25f}, kTol);
  b = Solid::build_analytic(cone(0.5f, 1, 2)).bounds();
  expect_vec_near(b.hi, {1, 1, 1}, kTol);

  // A plane is unbounded, through poses and unions; intersected with a box it is the box.
  const Aabb all = Aabb::everything();
  ShapeDef p = plane({1, 2, 3}, {0, 1, 0});
  p.rotation = quat_from_axis_angle({1, 0, 0}, 30);
  p.scale = 2;
  EXPECT_EQ(Solid::build_analytic(p).bounds().lo, all.lo);
  EXPECT_EQ(Solid::build_analytic(p).bounds().hi, all.hi);
  ShapeDef u = combine(ShapeType::csg_union, {p, sphere({0, 0, 0}, 1)});
  u.center = {5, 0, 0};
  EXPECT_EQ(Solid::build_analytic(u).bounds().hi, all.hi);
  const ShapeDef i = combine(ShapeType::csg_intersection, {p, box({2, 2, 2})});
  b = Solid::build_analytic(i).bounds();
  expect_vec_near(b.lo, {-1, -1, -1}, kTol);
  expect_vec_near(b.hi, {1, 1, 1}, kTol);
  const ShapeDef two = combine(ShapeType::csg_intersection, {box({2, 2, 2}), sphere({1, 0, 0}, 0.5f)});
  b = Solid::build_analytic(two).bounds();
  expect_vec_near(b.lo, {0.5f, -0.5f, -0.5f}, kTol);
  expect_vec_near(b.hi, {1, 0.5f, 0.5f}, kTol);
  const ShapeDef d = combine(ShapeType::csg_difference, {box({2, 2, 2}), sphere({3, 0, 0}, 2)});
  b = Solid::build_analytic(d).bounds();
  expect_vec_near(b.hi, {1, 1, 1}, kTol);
  const ShapeDef s = shell(sphere({0, 1, 0}, 1), 0.1f, "+y");
  b = Solid::build_analytic(s).bounds();
  expect_vec_near(b.lo, {-1, 0, -1}, kTol);
  expect_vec_near(b.hi, {1, 2, 1}, kTol);
}

TEST(Shapes, NormalsPointOutward) {
  const Solid s = Solid::build_analytic(sphere({1, 0, 0}, 0.5f));
  expect_vec_near(s.normal({1, 0, 2}, 1e-3f), {0, 0, 1}, 1e-4f);
  expect_vec_near(s.normal({1.3f, 0.4f, 0}, 1e-3f), {0.6f, 0.8f, 0}, 1e-4f);
  expect_vec_near(s.normal({1, -0.2f, 0}, 1e-3f), {0, -1, 0}, 1e-4f);  // from inside too
  // No gradient at a centre (the differences cancel exactly about the origin): +y.
  expect_vec_near(Solid::build_analytic(sphere({0, 0, 0}, 0.5f)).normal({0, 0, 0}, 1e-3f), {0, 1, 0}, 0);
  const Solid b = Solid::build_analytic(box({2, 2, 2}));
  expect_vec_near(b.normal({0.9f, 0.2f, 0.1f}, 1e-3f), {1, 0, 0}, 1e-4f);
  expect_vec_near(b.normal({0.1f, 0.2f, -2}, 1e-3f), {0, 0, -1}, 1e-4f);
  ShapeDef r = box({2, 4, 6});
  r.rotation = quat_from_axis_angle({0, 0, 1}, 90);
  expect_vec_near(Solid::build_analytic(r).normal({0.3f, 1.5f, 0}, 1e-3f), {0, 1, 0}, 1e-4f);
  const Solid c = Solid::build_analytic(cylinder(1, 2, true));
  expect_vec_near(c.normal({0.2f, 1.5f, 0}, 1e-3f), {0, 1, 0}, 1e-4f);
  expect_vec_near(c.normal({0, 0.3f, 1.5f}, 1e-3f), {0, 0, 1}, 1e-4f);
  const Solid p = Solid::build_analytic(plane({0, 0, 0}, {1, 1, 0}));
  const float h = 1 / std::sqrt(2.0f);
  expect_vec_near(p.normal({3, -1, 2}, 1e-3f), {h, h, 0}, 1e-4f);
  // The cone's slant normal is (2, 1) / sqrt(5) in the (radius, y) half-plane.
  const Solid k = Solid::build_analytic(cone(1, 0, 2));
  const float s5 = std::sqrt(5.0f);
  expect_vec_near(k.normal({1, 0.5f, 0}, 1e-3f), {2 / s5, 1 / s5, 0}, 1e-3f);
}

// --- Every primitive is a distance: never steeper than 1 ---------------------

TEST(Shapes, PrimitivesAreOneLipschitz) {
  ShapeDef posed = cone(1, 0.3f, 1.5f);
  posed.rotation = quat_from_euler({20, -35, 70});
  posed.center = {0.3f, -0.2f, 0.1f};
  posed.scale = 1.7f;
  const std::vector<ShapeDef> shapes = {
      sphere({0.2f, 0, -0.1f}, 0.7f), box({1, 2, 0.5f}),           cylinder(0.8f, 1.5f, true),
      cylinder(0.8f, 1.5f, false, 0.1f), capsule(0.4f, 1.2f),      cone(1, 0, 2),
      cone(0.6f, 1.1f, 1.2f),         torus(1, 0.3f),              plane({0, 0.5f, 0}, {1, 2, -1}),
      posed};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-3, 3);
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Solid s = Solid::build_analytic(shapes[k]);
    int violations = 0;
    for (int i = 0; i < 1000; ++i) {
      const Vec3 a{u(rng), u(rng), u(rng)};
      // Half the pairs close together, where a wrong gradient shows most.
      const float reach = i % 2 ? 0.05f : 3.0f;
      const Vec3 b = a + Vec3{u(rng), u(rng), u(rng)} * (reach / 3);
      if (std::abs(s.distance(a) - s.distance(b)) > length(a - b) + 1e-5f) ++violations;
    }
    EXPECT_EQ(violations, 0) << "shape " << k;
  }
}

// --- Meshes ----------------------------------------------------------------------

TEST(Shapes, MeshErrorsNameTheFile) {
  ShapeDef m = primitive(ShapeType::mesh);
  m.file = "no-such-mesh.obj";
  m.voxel = 0.05f;
  m.thickness = 0.05f;
  const Expected<Solid> s = Solid::build(m, std::filesystem::temp_directory_path().string(), 0.2f, &load_mesh_file);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().text().find("no-such-mesh.obj"), std::string::npos) << s.error().text();
  // Without files to read, a mesh in an analytic tree is a point.
  m.center = {1, 0, 0};
  EXPECT_NEAR(dist(m, {1, 2, 0}), 2.0f, kTol);
}

TEST(Shapes, MeshFromFileRelativeToFolder) {
  const auto dir = std::filesystem::temp_directory_path() / "wisp-test-shapes";
  std::filesystem::create_directories(dir);
  {
    // A unit cube about the origin, faces counter-clockwise seen from outside.
    std::ofstream out(dir / "cube.obj");
    out << "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
           "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n";
  }
  ShapeDef m = primitive(ShapeType::mesh);
  m.file = "cube.obj";
  m.voxel = 0.02f;
  m.thickness = 0.02f;
  m.center = {2, 0, 0};
  m.scale = 2;  // a cube of side 2 about (2, 0, 0)
  const Expected<Solid> s = Solid::build(m, dir.string(), 0.2f, &load_mesh_file);
  ASSERT_TRUE(s.ok()) << s.error().text();
  EXPECT_TRUE(s->has_mesh());
  // Within the band the field is the exact distance, up to the grid's interpolation.
  EXPECT_NEAR(s->distance({3.1f, 0, 0}), 0.1f, 0.05f);
  EXPECT_NEAR(s->distance({2, 0.9f, 0}), -0.1f, 0.05f);
  EXPECT_LT(s->distance({2, 0, 0}), 0.0f);
  EXPECT_GT(s->distance({5, 0, 0}), 0.0f);
  const Aabb b = s->bounds();
  EXPECT_NEAR(b.lo.x, 1.0f, 0.05f);
  EXPECT_NEAR(b.hi.x, 3.0f, 0.05f);
  EXPECT_NEAR(b.hi.y, 1.0f, 0.05f);
  std::filesystem::remove_all(dir);
}

TEST(Shapes, BuildMatchesBuildAnalyticWithoutMeshes) {
  const ShapeDef tree = combine(ShapeType::csg_difference, {box({2, 2, 2}), sphere({1, 1, 0}, 0.8f)});
  const Expected<Solid> built = Solid::build(tree, "", 0.1f, &load_mesh_file);
  ASSERT_TRUE(built.ok());
  EXPECT_FALSE(built->has_mesh());
  const Solid analytic = Solid::build_analytic(tree);
  for (Vec3 p : {Vec3{0, 0, 0}, Vec3{0.9f, 0.9f, 0}, Vec3{3, -1, 2}}) {
    EXPECT_EQ(built->distance(p), analytic.distance(p));
  }
}

}  // namespace
}  // namespace wisp
