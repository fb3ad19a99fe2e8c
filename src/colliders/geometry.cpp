// Colliders for pictures (wisp/geometry.h): the run-time colliders the
// engine uses, posed at any time, and their surfaces tessellated by surface
// nets (one vertex per cell the surface crosses, at the mean of its edge
// crossings; one quad per crossed grid edge), which follows any solid the
// distance describes: primitives, combinations and meshes alike.
#include "wisp/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "colliders/collider.h"

namespace wisp {

struct SceneGeometry::Impl {
  std::vector<Collider> colliders;
  float eps = 1e-4f;  // m, the normals' difference step
};

SceneGeometry::SceneGeometry() : p_(std::make_unique<Impl>()) {}
SceneGeometry::~SceneGeometry() = default;
SceneGeometry::SceneGeometry(SceneGeometry&&) noexcept = default;
SceneGeometry& SceneGeometry::operator=(SceneGeometry&&) noexcept = default;

SceneGeometry::SceneGeometry(const CompiledScene& scene) : SceneGeometry() {
  const SceneDef& def = scene.def();
  p_->eps = 0.05f * def.solver.particle_spacing;
  for (std::size_t c = 0; c < def.colliders.size(); ++c) {
    p_->colliders.push_back(make_collider(def.colliders[c], scene.solid(c)));
  }
}

std::size_t SceneGeometry::size() const { return p_->colliders.size(); }

void SceneGeometry::set_time(double t) {
  for (Collider& c : p_->colliders) move_collider(c, t);
}

ColliderPlacement SceneGeometry::placement(std::size_t c) const {
  const Collider& k = p_->colliders.at(c);
  if (!k.moves) return {Quat{}, {0, 0, 0}, k.pivot};
  return {k.now.rotation, k.now.translation, k.pivot};
}

bool SceneGeometry::container(std::size_t c) const { return p_->colliders.at(c).sign < 0; }

float SceneGeometry::distance(std::size_t c, Vec3 p) const {
  const Collider& k = p_->colliders[c];
  return k.solid.distance(k.to_rest(p));
}

Vec3 SceneGeometry::normal(std::size_t c, Vec3 p) const {
  const Collider& k = p_->colliders[c];
  const Vec3 n = k.solid.normal(k.to_rest(p), p_->eps);
  return k.moves ? rotate(k.now.rotation, n) : n;
}

float SceneGeometry::distance(Vec3 p) const {
  float d = std::numeric_limits<float>::max();
  for (std::size_t c = 0; c < p_->colliders.size(); ++c) d = std::min(d, distance(c, p));
  return d;
}

namespace {

Vec3 corner(const Aabb& b, int k) {
  return {k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
}

}  // namespace

void SceneGeometry::bounds(std::size_t c, Vec3 clip_lo, Vec3 clip_hi, Vec3& lo, Vec3& hi) const {
  const Collider& k = p_->colliders.at(c);
  const Aabb rest = intersection(k.solid.bounds(), Aabb::everything());
  Aabb world;
  if (rest.empty() || rest.lo.x < -1e30f || rest.hi.x > 1e30f || rest.lo.y < -1e30f || rest.hi.y > 1e30f ||
      rest.lo.z < -1e30f || rest.hi.z > 1e30f) {
    world = Aabb{clip_lo, clip_hi};
  } else {
    for (int i = 0; i < 8; ++i) world.add(k.to_world(corner(rest, i)));
  }
  const Aabb b = intersection(world, Aabb{clip_lo, clip_hi});
  lo = b.lo;
  hi = b.hi;
}

SurfaceMesh SceneGeometry::rest_mesh(std::size_t c, Vec3 clip_lo, Vec3 clip_hi, int resolution) const {
  SurfaceMesh mesh;
  const Collider& k = p_->colliders.at(c);
  const Aabb region = intersection(k.solid.bounds(), Aabb{clip_lo, clip_hi});
  if (region.empty() || resolution < 2) return mesh;
  const Vec3 ext = region.hi - region.lo;
  const float step = std::max({ext.x, ext.y, ext.z}) / static_cast<float>(resolution);
  if (!(step > 0)) return mesh;
  // Nodes beyond the region on every side, so a closed solid's surface is
  // closed, and off the region's edges by an odd fraction of a step: a node
  // exactly on a surface (a box face, a sphere's pole) makes cells that
  // share only a point.
  const float pad = 0.6180339f * step;
  const Vec3 lo = region.lo - Vec3{pad, pad, pad};
  const int n[3] = {static_cast<int>(ext.x / step) + 3, static_cast<int>(ext.y / step) + 3,
                    static_cast<int>(ext.z / step) + 3};
  auto node = [&](int i, int j, int l) {
    return (static_cast<std::size_t>(l) * static_cast<std::size_t>(n[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n[0]) + static_cast<std::size_t>(i);
  };
  auto position = [&](int i, int j, int l) {
    return lo + Vec3{static_cast<float>(i), static_cast<float>(j), static_cast<float>(l)} * step;
  };
  std::vector<float> d(static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]));
  for (int l = 0; l < n[2]; ++l) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) d[node(i, j, l)] = k.solid.distance(position(i, j, l));
    }
  }

  // A vertex in every cell whose corners differ in sign; cells are named by
  // their lowest node.
  constexpr uint32_t none = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> vertex(d.size(), none);
  static constexpr std::array<std::array<int, 2>, 12> edges{{{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                                             {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
  for (int l = 0; l + 1 < n[2]; ++l) {
    for (int j = 0; j + 1 < n[1]; ++j) {
      for (int i = 0; i + 1 < n[0]; ++i) {
        std::array<float, 8> v{};
        std::array<Vec3, 8> p{};
        int inside = 0;
        for (int q = 0; q < 8; ++q) {
          const int a = i + (q & 1), b = j + ((q >> 1) & 1), e = l + ((q >> 2) & 1);
          v[q] = d[node(a, b, e)];
          p[q] = position(a, b, e);
          inside += v[q] < 0 ? 1 : 0;
        }
        if (inside == 0 || inside == 8) continue;
        Vec3 sum{0, 0, 0};
        int count = 0;
        for (const auto& [a, b] : edges) {
          if ((v[a] < 0) == (v[b] < 0)) continue;
          const float t = v[a] / (v[a] - v[b]);
          sum += p[a] + (p[b] - p[a]) * t;
          ++count;
        }
        const Vec3 at = sum / static_cast<float>(count);
        vertex[node(i, j, l)] = static_cast<uint32_t>(mesh.positions.size());
        mesh.positions.push_back(at);
        mesh.normals.push_back(k.solid.normal(at, 0.25f * step));
      }
    }
  }

  // A quad for every grid edge the surface crosses, joining the four cells
  // around it. Listed as below, the cells go counter-clockwise about +x, -y
  // and +z for x, y and z edges; reversed where the solid is on the other side.
  auto quad = [&](uint32_t a, uint32_t b, uint32_t cc, uint32_t e, bool reverse) {
    if (a == none || b == none || cc == none || e == none) return;
    if (reverse) std::swap(b, e);
    for (uint32_t q : {a, b, cc, a, cc, e}) mesh.indices.push_back(q);
  };
  for (int l = 0; l + 1 < n[2]; ++l) {
    for (int j = 0; j + 1 < n[1]; ++j) {
      for (int i = 0; i + 1 < n[0]; ++i) {
        const bool in = d[node(i, j, l)] < 0;  // then the surface faces toward +axis
        if (j > 0 && l > 0 && in != (d[node(i + 1, j, l)] < 0)) {
          quad(vertex[node(i, j - 1, l - 1)], vertex[node(i, j, l - 1)], vertex[node(i, j, l)],
               vertex[node(i, j - 1, l)], !in);
        }
        if (i > 0 && l > 0 && in != (d[node(i, j + 1, l)] < 0)) {
          quad(vertex[node(i - 1, j, l - 1)], vertex[node(i, j, l - 1)], vertex[node(i, j, l)],
               vertex[node(i - 1, j, l)], in);
        }
        if (i > 0 && j > 0 && in != (d[node(i, j, l + 1)] < 0)) {
          quad(vertex[node(i - 1, j - 1, l)], vertex[node(i, j - 1, l)], vertex[node(i, j, l)],
               vertex[node(i - 1, j, l)], !in);
        }
      }
    }
  }
  return mesh;
}

}  // namespace wisp
