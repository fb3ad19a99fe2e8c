#include "colliders/solid.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <utility>

#include "wisp/mesh.h"

namespace wisp {
namespace {

// The distance of a combination with no children (the loader never makes
// one): nothing is solid, and a finite value keeps normals' differences and
// a parent's scale from producing inf or NaN.
constexpr float kNothing = 1e30f;

struct Vec2 {
  float x = 0, y = 0;
};
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator*(Vec2 a, float s) { return {a.x * s, a.y * s}; }
constexpr float dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline float length(Vec2 a) { return std::sqrt(dot(a, a)); }

bool is_combination(ShapeType t) {
  return t == ShapeType::csg_union || t == ShapeType::csg_intersection || t == ShapeType::csg_difference ||
         t == ShapeType::shell;
}

float radial(Vec3 p) { return std::sqrt(p.x * p.x + p.z * p.z); }

float box_distance(Vec3 half, Vec3 p) {
  const Vec3 d{std::abs(p.x) - half.x, std::abs(p.y) - half.y, std::abs(p.z) - half.z};
  const float inside = std::min(std::max(d.x, std::max(d.y, d.z)), 0.0f);
  return length(cwise_max(d, Vec3{})) + inside;
}

// A solid of revolution reduced to the (radius, y) half-plane: the distance
// to the rectangle [0, r] x [-hh, hh].
float capped_cylinder_distance(float r, float hh, Vec3 p) {
  const Vec2 d{radial(p) - r, std::abs(p.y) - hh};
  const float inside = std::min(std::max(d.x, d.y), 0.0f);
  return length(Vec2{std::max(d.x, 0.0f), std::max(d.y, 0.0f)}) + inside;
}

// The wall is the annulus [r - t, r] in radius; taking max with the height
// slab is exact along the wall and a lower bound past the rim.
float open_tube_distance(float r, float t, float hh, Vec3 p) {
  return std::max(std::abs(radial(p) - (r - 0.5f * t)) - 0.5f * t, std::abs(p.y) - hh);
}

float capsule_distance(float r, float hh, Vec3 p) {
  const float y = std::clamp(p.y, -hh, hh);
  return length(p - Vec3{0, y, 0}) - r;
}

// Exact frustum distance in the (radius, y) half-plane: the nearer of the
// nearest cap (ca) and the slant side (cb); inside when behind the slant and
// between the caps.
float capped_cone_distance(float r_bottom, float r_top, float hh, Vec3 p) {
  const Vec2 q{radial(p), p.y};
  const Vec2 top{r_top, hh};
  const Vec2 slant{r_top - r_bottom, 2.0f * hh};  // bottom rim to top rim; top - s * slant walks down the side
  const float cap_r = q.y < 0 ? r_bottom : r_top;
  const Vec2 ca{q.x - std::min(q.x, cap_r), std::abs(q.y) - hh};
  const float slant2 = dot(slant, slant);
  const float s = slant2 > 0 ? std::clamp(dot(top - q, slant) / slant2, 0.0f, 1.0f) : 0.0f;
  const Vec2 cb = q - top + slant * s;
  const float sign = (cb.x < 0 && ca.y < 0) ? -1.0f : 1.0f;
  return sign * std::sqrt(std::min(dot(ca, ca), dot(cb, cb)));
}

float torus_distance(float ring, float tube, Vec3 p) { return length(Vec2{radial(p) - ring, p.y}) - tube; }

// A plane's everything box must stay everything: its corners would overflow
// under rotation and scale.
bool unbounded(const Aabb& b) {
  constexpr float big = std::numeric_limits<float>::max();
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(b.lo[i]) < big) || !(std::abs(b.hi[i]) < big)) return true;
  }
  return false;
}

Aabb to_parent(const Pose& pose, const Aabb& b) {
  if (b.empty()) return b;
  if (unbounded(b)) return Aabb::everything();
  Aabb out;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner{(i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z};
    out.add(pose.to_parent(corner));
  }
  return out;
}

void parse_open(const std::string& open, SolidNode& n) {
  n.open_axis = -1;
  n.open_sign = 1;
  if (open.size() != 2 || (open[0] != '+' && open[0] != '-')) return;
  if (open[1] < 'x' || open[1] > 'z') return;
  n.open_axis = open[1] - 'x';
  n.open_sign = open[0] == '+' ? 1.0f : -1.0f;
}

SolidNode make_node(const ShapeDef& s) {
  SolidNode n;
  n.type = s.type;
  n.pose.rotation = normalized(s.rotation);
  n.pose.turns = !(n.pose.rotation == Quat{});
  n.pose.translation = s.center;
  n.pose.scale = s.scale;
  const Vec3 normal = normalized(s.normal);
  n.normal = normal == Vec3{} ? Vec3{0, 1, 0} : normal;
  n.size = s.size;
  n.radius = s.radius;
  n.top_radius = s.top_radius;
  n.tube_radius = s.tube_radius;
  n.height = s.height;
  n.thickness = s.thickness;
  n.capped = s.capped;
  parse_open(s.open, n);
  return n;
}

// The same pre-order walk as Solid::add, so the k-th mesh found here is the
// k-th mesh node there.
// Each with the product of the scales above and at it, since the mesh's field
// is built in the file's units and its voxel, band and wall are given in metres.
struct MeshNode {
  const ShapeDef* def;
  float scale;
};

void collect_meshes(const ShapeDef& s, float scale, std::vector<MeshNode>& out) {
  scale *= s.scale;
  if (s.type == ShapeType::mesh) out.push_back({&s, scale});
  if (!is_combination(s.type)) return;
  for (const ShapeDef& c : s.children) collect_meshes(c, scale, out);
}

// Fields already built, by file (and its size and time, so an edited file is
// read again) and options: the loader checks a scene's meshes and the world
// then uses them, and a test may build the same scene many times.
struct MeshKey {
  std::string path;
  std::uintmax_t size;
  std::filesystem::file_time_type written;
  float voxel, band, thickness;
  bool operator==(const MeshKey&) const = default;
};

std::shared_ptr<const MeshSdf>* cached(const MeshKey& key, std::shared_ptr<const MeshSdf> add = nullptr) {
  static std::mutex lock;
  static std::vector<std::pair<MeshKey, std::shared_ptr<const MeshSdf>>> cache;
  constexpr std::size_t kKept = 8;
  const std::lock_guard<std::mutex> hold(lock);
  if (add) {
    if (cache.size() >= kKept) cache.erase(cache.begin());
    cache.emplace_back(key, std::move(add));
    return &cache.back().second;
  }
  for (auto& [k, sdf] : cache) {
    if (k == key) return &sdf;
  }
  return nullptr;
}

Expected<std::shared_ptr<const MeshSdf>> load_mesh_sdf(const MeshNode& node, const std::string& folder, float band,
                                                       Solid::MeshReader read) {
  const ShapeDef& s = *node.def;
  const std::filesystem::path file(s.file);
  const std::string path = file.is_absolute() ? s.file : (std::filesystem::path(folder) / file).string();
  MeshSdfOptions options;
  options.voxel = s.voxel / node.scale;
  options.band = band / node.scale;
  options.thickness = s.thickness / node.scale;
  std::error_code ec;
  const MeshKey key{path, std::filesystem::file_size(path, ec), std::filesystem::last_write_time(path, ec),
                    options.voxel, options.band, options.thickness};
  if (!ec) {
    if (auto* hit = cached(key)) return *hit;
  }
  Expected<TriangleMesh> mesh = read(path);
  if (!mesh) return mesh.error();
  Expected<MeshSdf> sdf = MeshSdf::build(*mesh, options, path);
  if (!sdf) return sdf.error();
  auto shared = std::make_shared<const MeshSdf>(std::move(*sdf));
  if (!ec) cached(key, shared);
  return shared;
}

}  // namespace

Vec3 Pose::to_local(Vec3 p) const {
  const Vec3 moved = p - translation;
  const Vec3 turned = turns ? rotate(conjugate(rotation), moved) : moved;
  return scale == 1.0f ? turned : turned / scale;
}

Vec3 Pose::to_parent(Vec3 local) const { return rotate(rotation, local * scale) + translation; }

Expected<Solid> Solid::build(const ShapeDef& shape, const std::string& folder, float band, MeshReader read) {
  Solid solid;
  solid.band_ = band;
  solid.add(shape);
  std::vector<MeshNode> mesh_defs;
  collect_meshes(shape, 1.0f, mesh_defs);
  std::size_t next = 0;
  for (SolidNode& n : solid.nodes_) {
    if (n.type != ShapeType::mesh) continue;
    Expected<std::shared_ptr<const MeshSdf>> sdf = load_mesh_sdf(mesh_defs[next++], folder, band, read);
    if (!sdf) return sdf.error();
    n.mesh = static_cast<int32_t>(solid.meshes_.size());
    solid.meshes_.push_back(std::move(*sdf));
  }
  solid.bounds_ = solid.finish_bounds(0);
  return solid;
}

Solid Solid::build_analytic(const ShapeDef& shape) {
  Solid solid;
  solid.add(shape);
  for (SolidNode& n : solid.nodes_) {
    if (n.type != ShapeType::mesh) continue;
    n.type = ShapeType::sphere;
    n.radius = 0;
  }
  solid.bounds_ = solid.finish_bounds(0);
  return solid;
}

uint32_t Solid::add(const ShapeDef& shape) {
  const auto index = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back(make_node(shape));
  if (!is_combination(shape.type)) return index;
  // Children add their own children first, so this node's range in
  // children_ can only be appended once all of them are placed.
  std::vector<uint32_t> kids;
  kids.reserve(shape.children.size());
  for (const ShapeDef& c : shape.children) kids.push_back(add(c));
  nodes_[index].first_child = static_cast<uint32_t>(children_.size());
  nodes_[index].child_count = static_cast<uint32_t>(kids.size());
  children_.insert(children_.end(), kids.begin(), kids.end());
  return index;
}

Aabb Solid::primitive_bounds(const SolidNode& n) const {
  const float hh = 0.5f * n.height;
  switch (n.type) {
    case ShapeType::plane: return Aabb::everything();
    case ShapeType::box: return {n.size * -0.5f, n.size * 0.5f};
    case ShapeType::cylinder: return {{-n.radius, -hh, -n.radius}, {n.radius, hh, n.radius}};
    case ShapeType::capsule: return {{-n.radius, -hh - n.radius, -n.radius}, {n.radius, hh + n.radius, n.radius}};
    case ShapeType::cone: {
      const float r = std::max(n.radius, n.top_radius);
      return {{-r, -hh, -r}, {r, hh, r}};
    }
    case ShapeType::torus: {
      const float r = n.radius + n.tube_radius;
      return {{-r, -n.tube_radius, -r}, {r, n.tube_radius, r}};
    }
    case ShapeType::mesh: return n.mesh >= 0 ? meshes_[n.mesh]->bounds() : Aabb{};
    default: return {{-n.radius, -n.radius, -n.radius}, {n.radius, n.radius, n.radius}};  // sphere
  }
}

Aabb Solid::finish_bounds(uint32_t node) {
  SolidNode& n = nodes_[node];  // nodes_ no longer grows, so the reference stays valid
  if (!is_combination(n.type)) {
    n.local_bounds = primitive_bounds(n);
    return to_parent(n.pose, n.local_bounds);
  }
  Aabb b;  // empty
  for (uint32_t i = 0; i < n.child_count; ++i) {
    const Aabb c = finish_bounds(children_[n.first_child + i]);
    if (i == 0) {
      b = c;
    } else if (n.type == ShapeType::csg_union) {
      b = union_of(b, c);
    } else if (n.type == ShapeType::csg_intersection) {
      b = intersection(b, c);
    }
    // difference keeps the first child's bounds; a shell has one child.
  }
  n.local_bounds = b;
  return to_parent(n.pose, n.local_bounds);
}

float Solid::node_distance(uint32_t node, Vec3 p) const {
  const SolidNode& n = nodes_[node];
  const Vec3 local = n.pose.to_local(p);
  const float d = is_combination(n.type) ? combination_distance(n, local) : primitive_distance(n, local);
  return n.pose.scale * d;
}

float Solid::primitive_distance(const SolidNode& n, Vec3 local) const {
  const float hh = 0.5f * n.height;
  switch (n.type) {
    case ShapeType::plane: return dot(local, n.normal);
    case ShapeType::box: return box_distance(n.size * 0.5f, local);
    case ShapeType::cylinder:
      return n.capped ? capped_cylinder_distance(n.radius, hh, local)
                      : open_tube_distance(n.radius, n.thickness, hh, local);
    case ShapeType::capsule: return capsule_distance(n.radius, hh, local);
    case ShapeType::cone: return capped_cone_distance(n.radius, n.top_radius, hh, local);
    case ShapeType::torus: return torus_distance(n.radius, n.tube_radius, local);
    case ShapeType::mesh: return n.mesh >= 0 ? meshes_[n.mesh]->distance(local) : length(local);
    default: return length(local) - n.radius;  // sphere (and point, disc: never colliders)
  }
}

float Solid::combination_distance(const SolidNode& n, Vec3 local) const {
  if (n.child_count == 0) return kNothing;
  const uint32_t* kids = children_.data() + n.first_child;
  const float first = node_distance(kids[0], local);
  float d = first;
  switch (n.type) {
    case ShapeType::csg_union:
      for (uint32_t i = 1; i < n.child_count; ++i) d = std::min(d, node_distance(kids[i], local));
      return d < 0 ? union_depth(n, local) : d;  // outside every child the minimum is exact
    case ShapeType::csg_intersection:
      for (uint32_t i = 1; i < n.child_count; ++i) d = std::max(d, node_distance(kids[i], local));
      return d;
    case ShapeType::csg_difference:
      for (uint32_t i = 1; i < n.child_count; ++i) d = std::max(d, -node_distance(kids[i], local));
      return d;
    default: break;  // shell
  }
  const float t = n.thickness;
  d = std::abs(first + 0.5f * t) - 0.5f * t;
  if (n.open_axis < 0) return d;
  // Cut the wall off at one thickness short of the child's extent on the open
  // side, which removes that cap whole. local_bounds is the child's box here.
  const int a = n.open_axis;
  const float edge = n.open_sign > 0 ? n.local_bounds.hi[a] : n.local_bounds.lo[a];
  return std::max(d, n.open_sign * local[a] - (n.open_sign * edge - t));
}

// Inside a union, the minimum of the children's distances is the distance to
// the nearest child's own surface, even where that surface lies inside
// another child: where two parts of a container meet, it would put a wall.
// So a child bounds the depth only if the point of its surface nearest p is
// not inside (or on) another child. When every such point is, p is at least
// as deep as the deepest child says and no wall is near that we can tell:
// the band, where nothing acts, stands for that.
float Solid::union_depth(const SolidNode& n, Vec3 p) const {
  const uint32_t* kids = children_.data() + n.first_child;
  const float touch = 1e-4f * std::max(band_, 1e-3f);
  float nearest = std::numeric_limits<float>::infinity(), deepest = 0;
  for (uint32_t i = 0; i < n.child_count; ++i) {
    const float d = node_distance(kids[i], p);
    if (d >= 0) continue;
    deepest = std::max(deepest, -d);
    if (-d >= nearest) continue;
    const Vec3 q = p - node_normal(kids[i], p) * d;  // the child's surface point nearest p
    bool buried = false;
    for (uint32_t j = 0; j < n.child_count && !buried; ++j) {
      buried = j != i && node_distance(kids[j], q) < touch;
    }
    if (!buried) nearest = -d;
  }
  return -(std::isinf(nearest) ? std::max(deepest, band_) : std::max(nearest, deepest));
}

Vec3 Solid::node_normal(uint32_t node, Vec3 p) const {
  const float eps = 1e-3f * std::max(band_, 1e-3f);
  const Vec3 ex{eps, 0, 0}, ey{0, eps, 0}, ez{0, 0, eps};
  return normalized(Vec3{node_distance(node, p + ex) - node_distance(node, p - ex),
                         node_distance(node, p + ey) - node_distance(node, p - ey),
                         node_distance(node, p + ez) - node_distance(node, p - ez)});
}

int Solid::faces(Vec3 p, float eps, Face* out) const {
  const SolidNode& n = nodes_[0];
  const bool box = n.type == ShapeType::box, cylinder = n.type == ShapeType::cylinder && n.capped;
  if (!box && !cylinder) {
    out[0] = {distance(p), normal(p, eps)};
    return 1;
  }
  // The faces' planes (and a cylinder's side) in the shape's frame, placed as it is.
  const Vec3 local = n.pose.to_local(p);
  const auto place = [&](float d, Vec3 normal_local) {
    return Face{n.pose.scale * d, n.pose.turns ? rotate(n.pose.rotation, normal_local) : normal_local};
  };
  const float hh = 0.5f * n.height;
  if (cylinder) {
    const float r = std::sqrt(local.x * local.x + local.z * local.z);
    const Vec3 radial = r > 0 ? Vec3{local.x / r, 0, local.z / r} : Vec3{1, 0, 0};
    out[0] = place(r - n.radius, radial);
    out[1] = place(local.y - hh, {0, 1, 0});
    out[2] = place(-local.y - hh, {0, -1, 0});
    return 3;
  }
  const Vec3 half = n.size * 0.5f;
  for (int a = 0; a < 3; ++a) {
    const Vec3 e{a == 0 ? 1.0f : 0.0f, a == 1 ? 1.0f : 0.0f, a == 2 ? 1.0f : 0.0f};
    out[2 * a] = place(local[a] - half[a], e);
    out[2 * a + 1] = place(-local[a] - half[a], -e);
  }
  return 6;
}

Vec3 Solid::normal(Vec3 p, float eps) const {
  // Central differences. (Four samples at a tetrahedron's corners cost two
  // fewer, but on a ridge, where two faces meet, they tilt the normal along
  // the ridge, and particles resting on a box's edge slid along it.)
  const Vec3 ex{eps, 0, 0}, ey{0, eps, 0}, ez{0, 0, eps};
  const Vec3 g{distance(p + ex) - distance(p - ex), distance(p + ey) - distance(p - ey),
               distance(p + ez) - distance(p - ez)};
  const Vec3 n = normalized(g);
  return n == Vec3{} ? Vec3{0, 1, 0} : n;
}

}  // namespace wisp
