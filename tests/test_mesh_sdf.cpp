// Mesh distance fields: exact point-triangle distances, fields that match a
// brute-force signed distance, signs that survive grid rows running exactly
// through edges and vertices, open meshes read as shells, refusals that name
// the mesh, determinism, and the scenes' kettle.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "paths.h"
#include "colliders/mesh_sdf.h"

namespace wisp {
namespace {

// ---------------------------------------------------------------------------
// Meshes built here.

// The box [center - half, center + half], six faces of two triangles each,
// each wound counter-clockwise from outside; `skip_face` (0..5 for -x, +x,
// -y, +y, -z, +z) leaves one out, for an open box.
TriangleMesh box_mesh(Vec3 center, float half, int skip_face = -1) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k) {
    m.vertices.push_back(center + Vec3{k & 1 ? half : -half, k & 2 ? half : -half, k & 4 ? half : -half});
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      if (axis * 2 + side == skip_face) continue;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto corner = [&](int a, int b) { return uint32_t((side << axis) | (a << u) | (b << v)); };
      std::array<uint32_t, 4> q{corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
      // (u, v, axis) is right-handed, so this winds toward +axis; reverse it on the - side.
      if (side == 0) std::swap(q[1], q[3]);
      m.triangles.push_back({q[0], q[1], q[2]});
      m.triangles.push_back({q[0], q[2], q[3]});
    }
  }
  return m;
}

// An icosahedron subdivided `levels` times onto a sphere, sharing vertices.
TriangleMesh icosphere(Vec3 center, float radius, int levels) {
  const float t = (1 + std::sqrt(5.0f)) / 2;
  const Vec3 corners[12] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Vec3> unit(std::begin(corners), std::end(corners));
  for (Vec3& p : unit) p = normalized(p);
  std::vector<std::array<uint32_t, 3>> tris = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                               {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                               {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                               {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      if (auto it = midpoints.find(key); it != midpoints.end()) return it->second;
      unit.push_back(normalized(unit[a] + unit[b]));
      return midpoints[key] = uint32_t(unit.size() - 1);
    };
    std::vector<std::array<uint32_t, 3>> finer;
    for (const auto& f : tris) {
      const uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.insert(finer.end(), {{f[0], ab, ca}, {f[1], bc, ab}, {f[2], ca, bc}, {ab, bc, ca}});
    }
    tris = std::move(finer);
  }
  TriangleMesh m;
  for (const Vec3& p : unit) m.vertices.push_back(center + p * radius);
  m.triangles = std::move(tris);
  return m;
}

// The octahedron with vertices at center +- r on each axis.
TriangleMesh octahedron(Vec3 center, float r) {
  TriangleMesh m;
  for (int axis = 0; axis < 3; ++axis) {
    for (float s : {-r, r}) {
      Vec3 p = center;
      (axis == 0 ? p.x : axis == 1 ? p.y : p.z) += s;
      m.vertices.push_back(p);
    }
  }
  // One triangle per octant, its corners the +-x, +-y, +-z vertices of that octant.
  for (uint32_t sx = 0; sx < 2; ++sx) {
    for (uint32_t sy = 0; sy < 2; ++sy) {
      for (uint32_t sz = 0; sz < 2; ++sz) {
        std::array<uint32_t, 3> t{sx, 2 + sy, 4 + sz};
        // (x, y, z) winds outward in the +++ octant; each sign flipped mirrors it.
        if ((sx + sy + sz) % 2 == 0) std::swap(t[1], t[2]);
        m.triangles.push_back(t);
      }
    }
  }
  return m;
}

// The same surface as a triangle soup, every triangle with its own three
// vertices, as an STL file stores it.
TriangleMesh as_soup(const TriangleMesh& m) {
  TriangleMesh soup;
  for (const auto& t : m.triangles) {
    const uint32_t first = uint32_t(soup.vertices.size());
    for (uint32_t v : t) soup.vertices.push_back(m.vertices[v]);
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  return soup;
}

// ---------------------------------------------------------------------------
// Brute force references.

float nearest_triangle_distance(const TriangleMesh& m, Vec3 p) {
  float best = INFINITY;
  for (const auto& t : m.triangles) {
    best = std::min(best, point_triangle_distance(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
  }
  return best;
}

// Inside a convex mesh wound outward: behind every face's plane.
bool inside_convex(const TriangleMesh& m, Vec3 p) {
  for (const auto& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]];
    if (dot(p - a, cross(m.vertices[t[1]] - a, m.vertices[t[2]] - a)) >= 0) return false;
  }
  return true;
}

bool inside_box(Vec3 center, float half, Vec3 p) {
  return std::fabs(p.x - center.x) < half && std::fabs(p.y - center.y) < half && std::fabs(p.z - center.z) < half;
}

// Sum of the solid angles the triangles subtend at p, over 4 pi
// (Van Oosterom and Strackee): 1 inside a closed outward surface, 0 outside,
// 2 where two parts of it overlap; independent of the field's ray parity.
double winding_number(const TriangleMesh& m, Vec3 p) {
  double total = 0;
  for (const auto& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]] - p, b = m.vertices[t[1]] - p, c = m.vertices[t[2]] - p;
    const double la = length(a), lb = length(b), lc = length(c);
    const double det = dot(a, cross(b, c));
    const double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    total += 2 * std::atan2(det, den);
  }
  return total / (4 * std::numbers::pi);
}

Vec3 random_point(std::mt19937& rng, const Aabb& box) {
  std::uniform_real_distribution<float> u(0, 1);
  const float x = u(rng), y = u(rng), z = u(rng);
  return {box.lo.x + x * (box.hi.x - box.lo.x), box.lo.y + y * (box.hi.y - box.lo.y),
          box.lo.z + z * (box.hi.z - box.lo.z)};
}

MeshSdfOptions options(float voxel, float band, float thickness = 0.0f) {
  MeshSdfOptions o;
  o.voxel = voxel;
  o.band = band;
  o.thickness = thickness;
  return o;
}

MeshSdf build_or_fail(const TriangleMesh& m, const MeshSdfOptions& o) {
  auto sdf = MeshSdf::build(m, o, "test mesh");
  EXPECT_TRUE(sdf.ok()) << sdf.error().text();
  return sdf.ok() ? std::move(*sdf) : MeshSdf{};
}

// Compares the field with the brute-force signed distance at `count` points
// drawn by `sample` that lie within the band. The tolerance: the field is a
// trilinear interpolation of exact node values of a 1-Lipschitz function, so
// it is exact where the distance is linear across a cell (flat and gently
// curved parts) and off by a quarter to a half of a voxel where a cell
// straddles a crease (where two faces are equally near, as inside a box's
// edge); 0.6 voxel bounds both. Points are kept 2 voxels inside the band, so
// that no node of their cell is clamped to it.
template <class Sample, class InsideTest>
void expect_matches_brute_force(const TriangleMesh& m, const MeshSdf& sdf, const MeshSdfOptions& o, Sample sample,
                                InsideTest inside, int count) {
  std::mt19937 rng(12345);
  int checked = 0, tries = 0;
  while (checked < count && ++tries < 100 * count) {
    const Vec3 p = sample(rng);
    const float unsigned_d = nearest_triangle_distance(m, p);
    if (unsigned_d >= o.band - 2 * o.voxel) continue;
    const float expected = inside(p) ? -unsigned_d : unsigned_d;
    ASSERT_NEAR(sdf.distance(p), expected, 0.6f * o.voxel) << "at (" << p.x << ", " << p.y << ", " << p.z << ")";
    ++checked;
  }
  EXPECT_EQ(checked, count);
}

// ---------------------------------------------------------------------------
// point_triangle_distance.

TEST(MeshSdf, PointTriangleDistanceInEachRegion) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  struct Case {
    Vec3 p;
    float expected;
  };
  const Case cases[] = {
      {{0.25f, 0.25f, 2}, 2.0f},                    // face: straight above it
      {{0.2f, 0.3f, -0.5f}, 0.5f},                  // face, from below
      {{0.5f, -1, 1}, std::sqrt(2.0f)},             // edge ab, nearest (0.5, 0, 0)
      {{-2, 0.5f, 0}, 2.0f},                        // edge ca, in the plane
      {{1, 1, 0}, std::sqrt(0.5f)},                 // edge bc, nearest (0.5, 0.5, 0)
      {{-1, -1, 0}, std::sqrt(2.0f)},               // vertex a
      {{2, -1, 1}, std::sqrt(3.0f)},                // vertex b
      {{-1, 3, 0}, std::sqrt(5.0f)},                // vertex c
      {{0.3f, 0.2f, 0}, 0.0f},                      // on the face
  };
  for (const Case& k : cases) {
    // The same from every starting corner and either winding.
    EXPECT_NEAR(point_triangle_distance(k.p, a, b, c), k.expected, 1e-6f);
    EXPECT_NEAR(point_triangle_distance(k.p, b, c, a), k.expected, 1e-6f);
    EXPECT_NEAR(point_triangle_distance(k.p, c, b, a), k.expected, 1e-6f);
  }
}

TEST(MeshSdf, PointTriangleDistanceOfZeroAreaTriangles) {
  // Three collinear corners: the distance to the segment from (0,0,0) to (2,0,0).
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{2, 0, 0};
  EXPECT_NEAR(point_triangle_distance({1, 1, 0}, a, b, c), 1.0f, 1e-6f);
  EXPECT_NEAR(point_triangle_distance({1.5f, 0, -3}, a, b, c), 3.0f, 1e-6f);
  EXPECT_NEAR(point_triangle_distance({3, 0, 0}, a, b, c), 1.0f, 1e-6f);
  EXPECT_NEAR(point_triangle_distance({-1, 0, 1}, c, a, b), std::sqrt(2.0f), 1e-6f);
  // Two corners at one point, and all three.
  EXPECT_NEAR(point_triangle_distance({1, 1, 0}, a, a, {0, 2, 0}), 1.0f, 1e-6f);
  EXPECT_NEAR(point_triangle_distance({1, 2, 5}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}), 2.0f, 1e-6f);
  // A sliver (its apex 1e-7 off the base) is measured as the thin triangle it is, not as NaN.
  const float sliver = point_triangle_distance({0.5f, 0, 1}, a, {1, 0, 0}, {0.5f, 1e-7f, 0});
  EXPECT_NEAR(sliver, 1.0f, 1e-6f);
}

// ---------------------------------------------------------------------------
// Closed meshes.

TEST(MeshSdf, ClosedBoxMatchesTheBruteForceSignedDistance) {
  // Off the grid's round numbers, so that its rows cross faces at arbitrary points.
  const Vec3 center{0.0123f, -0.0071f, 0.0042f};
  const TriangleMesh m = box_mesh(center, 0.5f);
  const MeshSdfOptions o = options(0.02f, 0.2f);
  const MeshSdf sdf = build_or_fail(m, o);
  EXPECT_TRUE(sdf.watertight());
  EXPECT_NEAR(sdf.bounds().lo.x, center.x - 0.5f, 1e-6f);
  EXPECT_NEAR(sdf.bounds().hi.y, center.y + 0.5f, 1e-6f);
  const Aabb around = sdf.bounds().grown(o.band);
  expect_matches_brute_force(
      m, sdf, o, [&](std::mt19937& rng) { return random_point(rng, around); },
      [&](Vec3 p) { return inside_box(center, 0.5f, p); }, 2000);
  // Deep inside, beyond the band, every node holds -band; far outside is past it.
  EXPECT_FLOAT_EQ(sdf.distance(center), -o.band);
  EXPECT_FLOAT_EQ(sdf.distance(center + Vec3{0.2f, -0.1f, 0.25f}), -o.band);
  EXPECT_GE(sdf.distance(center + Vec3{3, 0, 0}), o.band);
  EXPECT_GE(sdf.distance(center + Vec3{0.7f, 0.7f, 0.7f}), o.band);
}

TEST(MeshSdf, ClosedSphereMatchesTheBruteForceSignedDistance) {
  const Vec3 center{0.013f, -0.021f, 0.007f};
  const TriangleMesh m = icosphere(center, 0.5f, 3);
  ASSERT_EQ(m.triangles.size(), 1280u);
  const MeshSdfOptions o = options(0.02f, 0.1f);
  const MeshSdf sdf = build_or_fail(m, o);
  EXPECT_TRUE(sdf.watertight());
  // The sign from the polyhedron's own faces: the analytic sphere differs from
  // it in the slivers between its chords and the sphere.
  auto near_surface = [&](std::mt19937& rng) {
    std::normal_distribution<float> gauss;
    std::uniform_real_distribution<float> offset(-o.band, o.band);
    const Vec3 dir = normalized(Vec3{gauss(rng), gauss(rng), gauss(rng)});
    return center + dir * (0.5f + offset(rng));
  };
  expect_matches_brute_force(m, sdf, o, near_surface, [&](Vec3 p) { return inside_convex(m, p); }, 2000);
  EXPECT_FLOAT_EQ(sdf.distance(center), -o.band);
  EXPECT_LT(sdf.distance(center + Vec3{0.3f, 0.1f, -0.1f}), 0.0f);
  EXPECT_GT(sdf.distance(center + Vec3{0.62f, 0, 0}), 0.0f);
  EXPECT_GE(sdf.distance(center + Vec3{0, -2, 0}), o.band);
}

// A box and an octahedron on the grid's own lattice: rows run exactly along
// the box's edges and through the diagonals of its faces, and through the
// octahedron's apexes, where four triangles meet in the rows' view. A
// crossing counted twice or not at all there turns a whole row inside out,
// so every node must still have the sign of the analytic inside test.
TEST(MeshSdf, RowsThroughEdgesAndVerticesKeepTheSign) {
  // 1/32 m voxels, and corners, band and margin in whole voxels: nodes lie on
  // the lattice of multiples of 1/32, exactly, in float.
  const float voxel = 1.0f / 32;
  const MeshSdfOptions o = options(voxel, 4 * voxel);
  const TriangleMesh box = box_mesh({0, 0, 0}, 0.5f);
  const TriangleMesh octa = octahedron({0, 0, 0}, 0.5f);
  for (const TriangleMesh* m : {&box, &octa}) {
    const MeshSdf sdf = build_or_fail(*m, o);
    EXPECT_TRUE(sdf.watertight());
    int checked = 0;
    for (int i = -24; i <= 24; ++i) {
      for (int j = -24; j <= 24; ++j) {
        for (int k = -24; k <= 24; ++k) {
          const Vec3 p{float(i) * voxel, float(j) * voxel, float(k) * voxel};
          if (nearest_triangle_distance(*m, p) < voxel / 2) continue;  // on the surface: either sign is right
          const bool inside = inside_convex(*m, p);
          const float d = sdf.distance(p);
          ASSERT_EQ(d < 0, inside) << (m == &box ? "box" : "octahedron") << " at (" << i << ", " << j << ", " << k
                                   << ") voxels reads " << d;
          // Within the grid (21 voxels either side), a node holds the exact distance, clamped to the band.
          if (std::max({std::abs(i), std::abs(j), std::abs(k)}) <= 21) {
            ASSERT_NEAR(std::fabs(d), std::min(nearest_triangle_distance(*m, p), o.band), 1e-6f);
          }
          ++checked;
        }
      }
    }
    EXPECT_GT(checked, 100000);
  }
}

TEST(MeshSdf, MergesTheVerticesAnStlFileRepeats) {
  const TriangleMesh indexed = icosphere({0, 0, 0}, 0.4f, 2);
  const TriangleMesh soup = as_soup(indexed);
  const MeshSdfOptions o = options(0.02f, 0.08f);
  const MeshSdf a = build_or_fail(indexed, o), b = build_or_fail(soup, o);
  EXPECT_TRUE(b.watertight());
  // The same positions give the same field, node for node.
  std::mt19937 rng(7);
  for (int n = 0; n < 500; ++n) {
    const Vec3 p = random_point(rng, a.bounds().grown(0.1f));
    ASSERT_EQ(std::bit_cast<uint32_t>(a.distance(p)), std::bit_cast<uint32_t>(b.distance(p)));
  }
}

// Along rays from inside the box to well past the grid, successive readings
// change by no more than the step: the field is continuous, clamped right at
// the grid's far faces as at its near ones, and joins the bound outside it.
TEST(MeshSdf, FieldIsContinuousIntoAndBeyondTheGrid) {
  const TriangleMesh m = box_mesh({0.01f, 0.02f, -0.03f}, 0.3f);
  const MeshSdfOptions o = options(0.02f, 0.1f);
  const MeshSdf sdf = build_or_fail(m, o);
  const float step = o.voxel / 8;
  for (Vec3 dir : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, -1, 0}, Vec3{0, 0, 1}, Vec3{0, 0, -1},
                   normalized(Vec3{1, 1, 1}), normalized(Vec3{-1, 1, -1})}) {
    float last = sdf.distance({0.01f, 0.02f, -0.03f});
    for (int n = 1; n < 800; ++n) {
      const Vec3 p = Vec3{0.01f, 0.02f, -0.03f} + dir * (float(n) * step);
      const float d = sdf.distance(p);
      // Along an axis the interpolant's slope is a difference of two nodes
      // over a voxel, at most 1; diagonally up to sqrt(3).
      ASSERT_LE(std::fabs(d - last), std::sqrt(3.0f) * step * 1.001f + 1e-6f) << "step " << n;
      last = d;
    }
    // Far outside, a lower bound of the true distance, and at least the band.
    const Vec3 far = Vec3{0.01f, 0.02f, -0.03f} + dir * 3.0f;
    EXPECT_GE(sdf.distance(far), o.band);
    EXPECT_LE(sdf.distance(far), nearest_triangle_distance(m, far));
  }
  EXPECT_TRUE(std::isnan(sdf.distance({NAN, 0, 0})));
}

// The grid spans the box grown by band + one voxel: with everything in whole
// voxels its faces are known, and a reading exactly on a far face or corner
// uses the last cell at weight 1 (not a cell past the end).
TEST(MeshSdf, ReadsTheGridsFacesAndCorners) {
  const float voxel = 1.0f / 32;
  const MeshSdfOptions o = options(voxel, 4 * voxel);
  const MeshSdf sdf = build_or_fail(box_mesh({0, 0, 0}, 0.5f), o);
  const float face = 0.5f + o.band + voxel;  // 21 voxels
  EXPECT_EQ(sdf.node_count(), 43u * 43u * 43u);
  for (float x : {-face, face}) {
    for (float y : {-face, face}) {
      for (float z : {-face, face}) EXPECT_FLOAT_EQ(sdf.distance({x, y, z}), o.band);
    }
  }
  EXPECT_FLOAT_EQ(sdf.distance({face, 0, 0}), o.band);
  EXPECT_FLOAT_EQ(sdf.distance({0, face, 0.1f}), o.band);
  EXPECT_FLOAT_EQ(sdf.distance({0.2f, -0.3f, face}), o.band);
  EXPECT_NEAR(sdf.distance({face + 0.5f, 0, 0}), o.band + 0.5f, 1e-6f);
  EXPECT_NEAR(sdf.distance({-face - 0.3f, face + 0.4f, 0}), o.band + 0.5f, 1e-6f);
  // One voxel in from the far face, the band still holds exact distances.
  EXPECT_FLOAT_EQ(sdf.distance({0.5f + 3 * voxel, 0, 0}), 3 * voxel);
}

// ---------------------------------------------------------------------------
// Open meshes.

// 1/64 m voxels with the thickness and band in whole voxels, so that the
// sheet lies on a plane of nodes and readings there and one half-thickness
// off it are exact; between nodes the shell is linear in the offset.
TEST(MeshSdf, OpenSquareIsAShell) {
  const float voxel = 1.0f / 64, t = 2 * voxel;
  TriangleMesh square;
  square.vertices = {{-0.5f, 0, -0.5f}, {0.5f, 0, -0.5f}, {0.5f, 0, 0.5f}, {-0.5f, 0, 0.5f}};
  square.triangles = {{0, 2, 1}, {0, 3, 2}};
  const MeshSdfOptions o = options(voxel, 4 * voxel, t);
  const MeshSdf sdf = build_or_fail(square, o);
  EXPECT_FALSE(sdf.watertight());
  EXPECT_FLOAT_EQ(sdf.bounds().lo.y, -t / 2);
  EXPECT_FLOAT_EQ(sdf.bounds().hi.y, t / 2);
  EXPECT_NEAR(sdf.distance({0.1f, 0, 0.2f}), -t / 2, 1e-6f);
  EXPECT_NEAR(sdf.distance({-0.33f, t / 2, 0.05f}), 0.0f, 1e-6f);
  EXPECT_NEAR(sdf.distance({0.2f, -t / 2, -0.4f}), 0.0f, 1e-6f);
  EXPECT_NEAR(sdf.distance({0.2f, 0.3f * voxel, 0.1f}), -t / 2 + 0.3f * voxel, 1e-6f);
  EXPECT_NEAR(sdf.distance({0.2f, -3 * voxel, 0.1f}), 3 * voxel - t / 2, 1e-6f);
  // Past the band (from the shell's face) it reads the band; beyond the grid, more.
  EXPECT_NEAR(sdf.distance({0, o.band + t / 2, 0}), o.band, 1e-6f);
  EXPECT_GE(sdf.distance({0, 0.5f, 0}), o.band);
  // Past the sheet's edge, the distance to the edge, less half the thickness.
  EXPECT_NEAR(sdf.distance({0.5f + 2 * voxel, 0, 0}), 2 * voxel - t / 2, 1e-6f);
}

// A wall thicker than the voxel: the grid must reach the band past the
// shell's face, half the thickness farther out than the band past the mesh.
TEST(MeshSdf, ThickShellKeepsItsBand) {
  const float voxel = 1.0f / 64, t = 6 * voxel;
  TriangleMesh square;
  square.vertices = {{-0.5f, 0, -0.5f}, {0.5f, 0, -0.5f}, {0.5f, 0, 0.5f}, {-0.5f, 0, 0.5f}};
  square.triangles = {{0, 2, 1}, {0, 3, 2}};
  const MeshSdfOptions o = options(voxel, 4 * voxel, t);
  const MeshSdf sdf = build_or_fail(square, o);
  for (float side : {-1.0f, 1.0f}) {
    EXPECT_NEAR(sdf.distance({0.1f, side * t / 2, 0.1f}), 0.0f, 1e-6f);
    for (int n = 1; n <= 4; ++n) {
      const float off = float(n) * voxel;
      EXPECT_NEAR(sdf.distance({0.1f, side * (t / 2 + off), 0.1f}), off, 1e-6f) << n << " voxels off";
    }
    EXPECT_NEAR(sdf.distance({0.1f, side * (t / 2 + o.band + voxel), 0.1f}), o.band, 1e-6f);
  }
}

TEST(MeshSdf, OpenBoxIsAShellNotASolid) {
  const float voxel = 1.0f / 64, t = 2 * voxel;
  const TriangleMesh m = box_mesh({0, 0, 0}, 0.5f, /*skip_face=*/3);  // no lid
  EXPECT_EQ(m.triangles.size(), 10u);
  const MeshSdfOptions o = options(voxel, 4 * voxel, t);
  const MeshSdf sdf = build_or_fail(m, o);
  EXPECT_FALSE(sdf.watertight());
  EXPECT_NEAR(sdf.distance({0.1f, -0.5f, 0.2f}), -t / 2, 1e-6f);          // in the floor
  EXPECT_NEAR(sdf.distance({0.1f, -0.5f - t / 2, 0.2f}), 0.0f, 1e-6f);   // at its underside
  EXPECT_NEAR(sdf.distance({-0.5f + t / 2, 0.1f, 0.3f}), 0.0f, 1e-6f);   // at a wall's inner face
  // The air inside an open box is outside its solid.
  EXPECT_FLOAT_EQ(sdf.distance({0, 0, 0}), o.band);
  EXPECT_FLOAT_EQ(sdf.distance({0, 0.5f, 0}), o.band);  // where the lid would be
}

// ---------------------------------------------------------------------------
// Refusals.

void expect_refused(const TriangleMesh& m, const MeshSdfOptions& o, const std::string& says) {
  auto sdf = MeshSdf::build(m, o, "probe.obj");
  ASSERT_FALSE(sdf.ok()) << "expected an error saying " << says;
  EXPECT_EQ(sdf.error().kind, Error::Kind::invalid_input);
  EXPECT_EQ(sdf.error().text().rfind("probe.obj: ", 0), 0u) << sdf.error().text();
  EXPECT_NE(sdf.error().text().find(says), std::string::npos) << sdf.error().text();
}

TEST(MeshSdf, RefusesMeshesItCannotMeasure) {
  expect_refused(TriangleMesh{}, options(0.01f, 0.05f), "has no triangles");

  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}, {0, 0, 1}};
  expect_refused(flat, options(0.01f, 0.05f), "zero area");

  TriangleMesh broken = box_mesh({0, 0, 0}, 0.5f);
  broken.vertices[3].y = INFINITY;
  expect_refused(broken, options(0.01f, 0.05f), "vertex 4 is not finite");

  TriangleMesh dangling = box_mesh({0, 0, 0}, 0.5f);
  dangling.triangles[5][2] = 99;
  expect_refused(dangling, options(0.01f, 0.05f), "names vertex 100");

  // A 1 m box at 0.1 mm: about 10^12 nodes. Refused before any is allocated,
  // with the count and a voxel that would fit.
  expect_refused(box_mesh({0, 0, 0}, 0.5f), options(1e-4f, 0.05f), "nodes at a voxel of 0.0001 m");
  expect_refused(box_mesh({0, 0, 0}, 0.5f), options(1e-4f, 0.05f), "give a voxel of at least");

  expect_refused(box_mesh({0, 0, 0}, 0.5f, 3), options(0.01f, 0.05f, 0.0f), "is not closed");
  expect_refused(box_mesh({0, 0, 0}, 0.5f, 3), options(0.01f, 0.05f, 0.0f), "thickness > 0");

  expect_refused(box_mesh({0, 0, 0}, 0.5f), options(0.0f, 0.05f), "voxel must be a positive length");
  expect_refused(box_mesh({0, 0, 0}, 0.5f), options(0.01f, NAN), "band must be a positive length");
}

TEST(MeshSdf, TheSuggestedVoxelFits) {
  MeshSdfOptions o = options(1e-3f, 0.05f);
  o.max_nodes = 1'000'000;
  auto refused = MeshSdf::build(box_mesh({0, 0, 0}, 0.5f), o, "probe.obj");
  ASSERT_FALSE(refused.ok());
  const std::string text = refused.error().text();
  const std::string key = "give a voxel of at least ";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos) << text;
  o.voxel = std::stof(text.substr(at + key.size()));
  auto built = MeshSdf::build(box_mesh({0, 0, 0}, 0.5f), o, "probe.obj");
  ASSERT_TRUE(built.ok()) << built.error().text();
  EXPECT_LE(built->node_count(), o.max_nodes);
  EXPECT_GT(built->node_count(), o.max_nodes / 2);  // and is not needlessly coarse
}

// ---------------------------------------------------------------------------
// Determinism.

TEST(MeshSdf, SameMeshAndOptionsGiveBitIdenticalValues) {
  const TriangleMesh m = icosphere({0.01f, 0.02f, 0.03f}, 0.45f, 3);
  const MeshSdfOptions o = options(0.015f, 0.06f);
  const MeshSdf a = build_or_fail(m, o), b = build_or_fail(m, o);
  ASSERT_EQ(a.node_count(), b.node_count());
  std::mt19937 rng(99);
  for (int n = 0; n < 2000; ++n) {
    const Vec3 p = random_point(rng, a.bounds().grown(0.1f));
    ASSERT_EQ(std::bit_cast<uint32_t>(a.distance(p)), std::bit_cast<uint32_t>(b.distance(p)));
  }
}

// ---------------------------------------------------------------------------
// The scenes' kettle (made by scripts/make_kettle_obj.py).

TEST(MeshSdf, KettleIsAClosedSolid) {
  auto mesh = load_mesh_file(std::string(wisp::source_dir()) + "/scenes/meshes/kettle.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.error().text();
  EXPECT_LT(mesh->triangles.size(), 3000u);
  const MeshSdfOptions o = options(0.005f, 0.03f);
  auto sdf = MeshSdf::build(*mesh, o, "kettle.obj");
  ASSERT_TRUE(sdf.ok()) << sdf.error().text();
  EXPECT_TRUE(sdf->watertight());
  // 0.30 m wide and 0.25 m tall on the y axis, base at y = 0; the spout reaches to x = 0.242.
  const Aabb b = sdf->bounds();
  EXPECT_NEAR(b.lo.x, -0.15f, 1e-3f);
  EXPECT_NEAR(b.lo.z, -0.15f, 1e-3f);
  EXPECT_NEAR(b.hi.z, 0.15f, 1e-3f);
  EXPECT_NEAR(b.lo.y, 0.0f, 1e-6f);
  EXPECT_NEAR(b.hi.y, 0.25f, 1e-3f);
  EXPECT_NEAR(b.hi.x, 0.2423f, 1e-3f);
  EXPECT_FLOAT_EQ(sdf->distance({0, 0.1f, 0}), -o.band);  // the body's centre
  EXPECT_LT(sdf->distance({0.203f, 0.17f, 0}), 0.0f);     // on the spout's axis, past half way
  EXPECT_GT(sdf->distance({0, 0.1f, 1.0f}), o.band);      // 1 m away
  EXPECT_GT(sdf->distance({0, 0.26f, 0}), 0.0f);          // above the knob
  // The sign agrees with the winding number everywhere it is sure (one
  // voxel off the surface), and the winding number is 0 or 1: the spout and
  // the body are one surface, not two that overlap.
  std::mt19937 rng(2024);
  int inside = 0;
  for (int n = 0; n < 400; ++n) {
    const Vec3 p = random_point(rng, b.grown(0.02f));
    const double w = winding_number(*mesh, p);
    ASSERT_TRUE(std::fabs(w) < 1e-3 || std::fabs(w - 1) < 1e-3) << "winding number " << w;
    const float d = sdf->distance(p);
    if (std::fabs(d) < o.voxel) continue;
    ASSERT_EQ(d < 0, w > 0.5) << "at (" << p.x << ", " << p.y << ", " << p.z << ") reads " << d;
    inside += d < 0;
  }
  EXPECT_GT(inside, 50);
}

}  // namespace
}  // namespace wisp
