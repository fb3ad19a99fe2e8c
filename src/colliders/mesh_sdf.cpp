// Building a mesh's narrow-band distance field, and reading it back.
//
// The build has three passes, each over the triangles rather than the nodes,
// so that it costs what the surface costs and not what the grid's volume
// costs: unsigned distances near each triangle, then (for a watertight mesh)
// the sign from ray crossings along the grid's x rows, then the shell offset
// (for an open mesh).
#include "colliders/mesh_sdf.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

namespace wisp {
namespace {

// ---------------------------------------------------------------------------
// Point to triangle, in double: Ericson's region tests take differences of
// products of dot products, which cancel badly in float on long thin
// triangles, and the build must not care how a mesh was triangulated.

struct D3 {
  double x, y, z;
};
D3 to_d3(Vec3 v) { return {v.x, v.y, v.z}; }
D3 operator+(const D3& a, const D3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator-(const D3& a, const D3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator*(const D3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(const D3& a, const D3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(const D3& a, const D3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

double segment_distance_sq(const D3& p, const D3& a, const D3& b) {
  const D3 ab = b - a;
  const double len_sq = dot(ab, ab);
  const double t = len_sq > 0 ? std::clamp(dot(p - a, ab) / len_sq, 0.0, 1.0) : 0.0;
  const D3 d = p - (a + ab * t);
  return dot(d, d);
}

// Thinner than this (the sine of the angle at a below 1e-6), a triangle is a
// segment: its face region is narrower than the rounding of its vertices, and
// Ericson's barycentric denominator vanishes on it.
bool zero_area(const D3& ab, const D3& ac) {
  const D3 n = cross(ab, ac);
  return dot(n, n) <= 1e-12 * dot(ab, ab) * dot(ac, ac);
}

// A triangle with what every query of it needs, computed once.
struct Triangle {
  D3 a, b, c, ab, ac;
  bool flat;  // zero area: measured as its three edges
};

Triangle triangle(Vec3 a, Vec3 b, Vec3 c) {
  Triangle t{to_d3(a), to_d3(b), to_d3(c), {}, {}, false};
  t.ab = t.b - t.a;
  t.ac = t.c - t.a;
  t.flat = zero_area(t.ab, t.ac);
  return t;
}

double distance_sq(const D3& p, const Triangle& t) {
  const D3 &a = t.a, &b = t.b, &c = t.c, &ab = t.ab, &ac = t.ac;
  if (t.flat) {
    return std::min({segment_distance_sq(p, a, b), segment_distance_sq(p, b, c), segment_distance_sq(p, c, a)});
  }
  // Real-Time Collision Detection 5.1.5: find the Voronoi region of p.
  auto dist_sq = [&](const D3& q) { const D3 d = p - q; return dot(d, d); };
  const D3 ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return dist_sq(a);
  const D3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return dist_sq(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return dist_sq(a + ab * (d1 / (d1 - d3)));
  const D3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return dist_sq(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return dist_sq(a + ac * (d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    return dist_sq(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  }
  const double denom = 1 / (va + vb + vc);
  return dist_sq(a + ab * (vb * denom) + ac * (vc * denom));
}

// ---------------------------------------------------------------------------
// Validation.

Error refuse(std::string_view origin, std::string message) {
  return Error{Error::Kind::invalid_input, std::string(origin), std::move(message)};
}

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Status check_options(const MeshSdfOptions& o, std::string_view origin) {
  if (!(std::isfinite(o.voxel) && o.voxel > 0)) {
    return refuse(origin, fmt::format("the distance field's voxel must be a positive length in m, got {:g}", o.voxel));
  }
  if (!(std::isfinite(o.band) && o.band > 0)) {
    return refuse(origin, fmt::format("the distance field's band must be a positive length in m, got {:g}", o.band));
  }
  if (!(std::isfinite(o.thickness) && o.thickness >= 0)) {
    return refuse(origin, fmt::format("the thickness must be a length >= 0 in m, got {:g}", o.thickness));
  }
  return std::nullopt;
}

bool triangle_zero_area(const TriangleMesh& m, const std::array<uint32_t, 3>& t) {
  const D3 a = to_d3(m.vertices[t[0]]);
  return zero_area(to_d3(m.vertices[t[1]]) - a, to_d3(m.vertices[t[2]]) - a);
}

Status check_mesh(const TriangleMesh& m, std::string_view origin) {
  if (m.triangles.empty()) return refuse(origin, "has no triangles");
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Vec3 v = m.vertices[i];
    if (!finite(v)) {
      return refuse(origin, fmt::format("vertex {} is not finite ({:g}, {:g}, {:g})", i + 1, v.x, v.y, v.z));
    }
  }
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    for (const uint32_t v : m.triangles[i]) {
      if (v >= m.vertices.size()) {
        return refuse(origin, fmt::format("triangle {} names vertex {}, but there are {} vertices", i + 1, v + 1,
                                          m.vertices.size()));
      }
    }
  }
  const bool any_area = std::any_of(m.triangles.begin(), m.triangles.end(),
                                    [&](const auto& t) { return !triangle_zero_area(m, t); });
  if (!any_area) return refuse(origin, "has no surface: every one of its triangles has zero area");
  return std::nullopt;
}

// ---------------------------------------------------------------------------
// Watertightness.

// One index per distinct position: STL repeats each vertex in every triangle
// that uses it, and OBJ exporters often split vertices at UV or normal seams.
std::vector<uint32_t> merged_vertex_ids(const std::vector<Vec3>& v) {
  std::vector<uint32_t> order(v.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](uint32_t i) { return std::tuple(v[i].x, v[i].y, v[i].z, i); };
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
  std::vector<uint32_t> id(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const bool same = k > 0 && v[order[k]] == v[order[k - 1]];
    id[order[k]] = same ? id[order[k - 1]] : order[k];
  }
  return id;
}

// Every undirected edge in exactly two triangles. A triangle with two corners
// at one position is skipped: it encloses nothing, and a quad collapsed at a
// pole leaves one, whose edges would otherwise count as a hole.
bool is_watertight(const TriangleMesh& m) {
  const std::vector<uint32_t> id = merged_vertex_ids(m.vertices);
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  edges.reserve(m.triangles.size() * 3);
  for (const auto& t : m.triangles) {
    const uint32_t a = id[t[0]], b = id[t[1]], c = id[t[2]];
    if (a == b || b == c || c == a) continue;
    for (auto [u, v] : {std::pair(a, b), std::pair(b, c), std::pair(c, a)}) {
      edges.emplace_back(std::min(u, v), std::max(u, v));
    }
  }
  if (edges.empty()) return false;
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) return false;
    i = j;
  }
  return true;
}

// ---------------------------------------------------------------------------
// The grid.

// Per axis; beyond this the sign pass's exact integer arithmetic could overflow.
constexpr double kMaxNodesPerAxis = double(1 << 28);

struct Grid {
  Vec3 origin;
  float voxel = 1;
  int n[3] = {0, 0, 0};

  std::size_t nodes() const { return std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]); }
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(n[1]) + std::size_t(j)) * std::size_t(n[0]) + std::size_t(i);
  }
  float coord(int axis, int i) const { return origin[axis] + float(i) * voxel; }
  // The first and last node within [lo, hi] on an axis, clamped to the grid
  // (first > last when none is; lo and hi may be infinite).
  std::pair<int, int> span(int axis, double lo, double hi) const {
    const double o = origin[axis], last_node = n[axis] - 1, inv = 1.0 / voxel;
    const double first = std::clamp(std::ceil((lo - o) * inv), 0.0, last_node + 1);
    const double last = std::clamp(std::floor((hi - o) * inv), -1.0, last_node);
    return {int(first), int(last)};
  }
};

// Nodes per axis for a box grown by `margin`, in double so that a tiny voxel
// reports its node count instead of overflowing it.
std::array<double, 3> nodes_per_axis(const Aabb& b, double margin, double voxel) {
  std::array<double, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = std::ceil((double(b.hi[a]) - double(b.lo[a]) + 2 * margin) / voxel) + 1;
  return n;
}

double product(const std::array<double, 3>& n) { return n[0] * n[1] * n[2]; }

bool fits(const std::array<double, 3>& n, std::size_t max_nodes) {
  return product(n) <= double(max_nodes) && std::max({n[0], n[1], n[2]}) <= kMaxNodesPerAxis;
}

// The grid's margin holds the band past the solid's surface, plus a voxel so
// that every node in the band has neighbours to interpolate with.
double margin_for(double band, double half_thickness, double voxel) { return band + half_thickness + voxel; }

// `v` rounded up to three significant digits, so that the voxel a message
// suggests is no finer than the one found to fit.
double round_up_3(double v) {
  const double unit = std::pow(10.0, std::floor(std::log10(v)) - 2);
  return std::ceil(v / unit) * unit;
}

Error too_many_nodes(std::string_view origin, const std::array<double, 3>& n, const Aabb& b, const MeshSdfOptions& o,
                     double half_thickness) {
  // Coarsen until it fits (the margin shrinks with the voxel, so solve by steps).
  double voxel = o.voxel;
  bool found = false;
  for (int step = 0; step < 200 && !found; ++step) {
    voxel = round_up_3(voxel * 1.1);
    found = fits(nodes_per_axis(b, margin_for(o.band, half_thickness, voxel), voxel), o.max_nodes);
  }
  const std::string advice = found ? fmt::format("; give a voxel of at least {:g} m", voxel) : "; give a larger voxel";
  return refuse(origin,
                fmt::format("needs a distance field of {:.0f} x {:.0f} x {:.0f} = {:.4g} nodes at a voxel of {:g} m, "
                            "more than the {} allowed{}",
                            n[0], n[1], n[2], product(n), o.voxel, o.max_nodes, advice));
}

Aabb used_vertex_bounds(const TriangleMesh& m) {
  Aabb b;
  for (const auto& t : m.triangles) {
    for (const uint32_t v : t) b.add(m.vertices[v]);
  }
  return b;
}

Expected<Grid> plan_grid(const Aabb& b, const MeshSdfOptions& o, double half_thickness, std::string_view origin) {
  const double margin = margin_for(o.band, half_thickness, o.voxel);
  const std::array<double, 3> n = nodes_per_axis(b, margin, o.voxel);
  if (!fits(n, o.max_nodes)) return too_many_nodes(origin, n, b, o, half_thickness);
  Grid g;
  g.voxel = o.voxel;
  g.origin = {float(b.lo.x - margin), float(b.lo.y - margin), float(b.lo.z - margin)};
  for (int a = 0; a < 3; ++a) g.n[a] = int(n[a]);
  return g;
}

// ---------------------------------------------------------------------------
// Unsigned distances: each triangle lowers the nodes it can reach.

// A triangle and the disc (centre, radius, normal) that holds it, for a
// cheap lower bound of the distance to it. In double, like the exact test: a
// float normal of a thin triangle, or a float centre far from the origin,
// would put the bound past the true distance.
struct TriangleReach {
  Triangle exact;
  Vec3 lo, hi;        // bounds
  D3 center;          // of the disc, in the triangle's plane
  double radius = 0;  // of the disc
  D3 unit_normal;     // zero for a triangle of zero area (the disc is then a ball)
};

TriangleReach reach_of(Vec3 a, Vec3 b, Vec3 c) {
  TriangleReach t{triangle(a, b, c), cwise_min(a, cwise_min(b, c)), cwise_max(a, cwise_max(b, c)), {}, 0, {0, 0, 0}};
  const Triangle& e = t.exact;
  t.center = (e.a + e.b + e.c) * (1.0 / 3);
  auto dist = [&](const D3& v) { return std::sqrt(dot(v - t.center, v - t.center)); };
  // Slightly widened, so that rounding never makes the bound exceed the distance.
  t.radius = std::max({dist(e.a), dist(e.b), dist(e.c)}) * (1 + 1e-9);
  if (!e.flat) {
    const D3 n = cross(e.ab, e.ac);
    t.unit_normal = n * (1 / std::sqrt(dot(n, n)));
  }
  return t;
}

// The x interval of a row whose nodes are within `reach` of the triangle's
// plane (all of it, or none, for a plane parallel to x), as offsets from
// the triangle's centre; pd_yz is the row's offset from the plane at that x.
std::pair<double, double> slab_on_row(double n_x, double pd_yz, double reach) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (std::fabs(n_x) < 1e-9) return std::fabs(pd_yz) < reach ? std::pair(-inf, inf) : std::pair(0.0, -1.0);
  const double a = (-reach - pd_yz) / n_x, b = (reach - pd_yz) / n_x;
  return {std::min(a, b), std::max(a, b)};
}

// Lowers the nodes within `reach` of triangle t to their distance from it.
// Each row is cut to the ball around the disc and to the slab around its
// plane; then the distance to the disc (a lower bound of the exact one) skips
// the exact test wherever a nearer triangle has already lowered the node
// below it: on a smooth surface, all but the few triangles that face the node.
void lower_to_triangle(const Grid& g, const TriangleReach& t, float reach, std::vector<float>& values) {
  const auto [k0, k1] = g.span(2, double(t.lo.z) - reach, double(t.hi.z) + reach);
  const auto [j0, j1] = g.span(1, double(t.lo.y) - reach, double(t.hi.y) + reach);
  // The bound in double: in float, the in-plane distance's cancellation could
  // lift it past the true distance and skip the triangle that is nearest.
  const double ball = t.radius + reach, radius = t.radius;
  const D3 n = t.unit_normal, center = t.center;
  for (int k = k0; k <= k1; ++k) {
    const double z = g.coord(2, k), qz = z - center.z;
    for (int j = j0; j <= j1; ++j) {
      const double y = g.coord(1, j), qy = y - center.y;
      const double qyz_sq = qy * qy + qz * qz;
      const double rest = ball * ball - qyz_sq;
      if (rest < 0) continue;
      const double half = std::sqrt(rest);
      const double pd_yz = qy * n.y + qz * n.z;
      const auto [s0, s1] = slab_on_row(n.x, pd_yz, reach);
      const auto [i0, i1] = g.span(0, std::max({double(t.lo.x) - reach, center.x - half, center.x + s0}),
                                   std::min({double(t.hi.x) + reach, center.x + half, center.x + s1}));
      float* row = values.data() + g.index(0, j, k);
      for (int i = i0; i <= i1; ++i) {
        float& v = row[i];
        const double x = g.coord(0, i), qx = x - center.x;
        const double pd = qx * n.x + pd_yz;  // off the plane
        const double v_sq = double(v) * double(v);
        if (pd * pd >= v_sq) continue;
        const double lateral = std::sqrt(std::max(0.0, qx * qx + qyz_sq - pd * pd)) - radius;  // in it, past the disc
        if (lateral > 0 && pd * pd + lateral * lateral >= v_sq) continue;
        const float d = float(std::sqrt(distance_sq({x, y, z}, t.exact)));
        if (d < v) v = d;
      }
    }
  }
}

// ---------------------------------------------------------------------------
// The sign of a watertight mesh: parity of crossings along each x row.
//
// Rows often pass exactly through edges and vertices (a mesh modelled on the
// same round numbers as the grid), where a float test counts a crossing twice
// or not at all and a whole row turns inside out. So the test is exact: the
// vertices' y and z are snapped to an integer lattice (a fraction of a voxel
// fine, so the sign moves by less than that), the 2D orientation tests are
// exact in 64-bit integers, and a row on an edge or vertex is moved off it by
// an infinitesimal (epsilon, epsilon^2) in (y, z): simulation of simplicity,
// which decides every tie and decides it the same for both triangles on an
// edge, so a closed surface always gives an even count.

struct Lattice {
  double scale = 1;   // lattice units per m
  int64_t per_voxel = 1;
  double oy = 0, oz = 0;
};

Lattice lattice_for(const Grid& g) {
  // Coordinates up to 2^30 keep products of differences below 2^62.
  const int widest = std::max({g.n[0], g.n[1], g.n[2]});
  const int shift = 30 - int(std::bit_width(unsigned(widest)));
  Lattice l;
  l.per_voxel = int64_t{1} << std::max(shift, 0);
  l.scale = double(l.per_voxel) / double(g.voxel);
  l.oy = g.origin.y;
  l.oz = g.origin.z;
  return l;
}

struct P2 {
  int64_t y, z;
};

P2 snap(const Lattice& l, Vec3 v) {
  return {std::llround((v.y - l.oy) * l.scale), std::llround((v.z - l.oz) * l.scale)};
}

// Twice the signed area of (u, v, q): exact for lattice coordinates.
int64_t orient(P2 u, P2 v, P2 q) { return (v.y - u.y) * (q.z - u.z) - (v.z - u.z) * (q.y - u.y); }

// Whether q, moved by (epsilon, epsilon^2), is left of u -> v. Exactly the
// negation for v -> u, so two triangles on an edge never both claim a point.
bool left_of(P2 u, P2 v, P2 q) {
  const int64_t e = orient(u, v, q);
  if (e != 0) return e > 0;
  if (v.z != u.z) return v.z < u.z;  // d(orient)/dy = -(v.z - u.z), the epsilon term
  return v.y > u.y;                  // d(orient)/dz = v.y - u.y, the epsilon^2 term
}

int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int64_t ceil_div(int64_t a, int64_t b) { return -floor_div(-a, b); }

struct Crossing {
  uint64_t row;  // j + ny * k
  double x;
  bool operator<(const Crossing& o) const { return row != o.row ? row < o.row : x < o.x; }
};

// Where the x rows through the triangle's yz shadow cross it.
void add_crossings(const Grid& g, const Lattice& l, Vec3 a3, Vec3 b3, Vec3 c3, std::vector<Crossing>& out) {
  const P2 a = snap(l, a3), b = snap(l, b3), c = snap(l, c3);
  const int64_t area = orient(a, b, c);
  if (area == 0) return;  // edge-on to the rows: the perturbed rows miss it
  const bool ccw = area > 0;
  const int64_t s = l.per_voxel;
  const int j0 = int(std::max<int64_t>(0, ceil_div(std::min({a.y, b.y, c.y}), s)));
  const int j1 = int(std::min<int64_t>(g.n[1] - 1, floor_div(std::max({a.y, b.y, c.y}), s)));
  const int k0 = int(std::max<int64_t>(0, ceil_div(std::min({a.z, b.z, c.z}), s)));
  const int k1 = int(std::min<int64_t>(g.n[2] - 1, floor_div(std::max({a.z, b.z, c.z}), s)));
  for (int k = k0; k <= k1; ++k) {
    for (int j = j0; j <= j1; ++j) {
      const P2 q{j * s, k * s};
      if (left_of(a, b, q) != ccw || left_of(b, c, q) != ccw || left_of(c, a, q) != ccw) continue;
      // Barycentric weights, each the area opposite its vertex; all share the sign of `area`.
      const double wa = double(orient(b, c, q)), wb = double(orient(c, a, q)), wc = double(orient(a, b, q));
      const double x = (wa * a3.x + wb * b3.x + wc * c3.x) / (wa + wb + wc);
      out.push_back({uint64_t(j) + uint64_t(g.n[1]) * uint64_t(k), x});
    }
  }
}

// Negates the nodes between the first and second crossing of each row, the
// third and fourth, and so on. A closed surface gives an even count; an odd
// last crossing (impossible by the construction above) is left unpaired, so
// that it cannot turn the rest of its row inside out.
void negate_inside(const Grid& g, std::vector<Crossing>& crossings, std::vector<float>& values) {
  std::sort(crossings.begin(), crossings.end());
  for (std::size_t r = 0; r < crossings.size();) {
    std::size_t end = r;
    while (end < crossings.size() && crossings[end].row == crossings[r].row) ++end;
    const int j = int(crossings[r].row % uint64_t(g.n[1])), k = int(crossings[r].row / uint64_t(g.n[1]));
    for (std::size_t c = r; c + 1 < end; c += 2) {
      const double o = g.origin.x;
      const int i0 = int(std::max(0.0, std::ceil((crossings[c].x - o) / g.voxel)));
      const int i1 = int(std::min(double(g.n[0]), std::ceil((crossings[c + 1].x - o) / g.voxel)));
      for (int i = i0; i < i1; ++i) values[g.index(i, j, k)] = -values[g.index(i, j, k)];
    }
    r = end;
  }
}

void apply_sign(const Grid& g, const TriangleMesh& m, std::vector<float>& values) {
  const Lattice l = lattice_for(g);
  std::vector<Crossing> crossings;
  for (const auto& t : m.triangles) {
    add_crossings(g, l, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], crossings);
  }
  negate_inside(g, crossings, values);
}

}  // namespace

float point_triangle_distance(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  return float(std::sqrt(distance_sq(to_d3(p), triangle(a, b, c))));
}

Expected<MeshSdf> MeshSdf::build(const TriangleMesh& mesh, const MeshSdfOptions& options, std::string_view origin) {
  if (Status bad = check_mesh(mesh, origin)) return *bad;
  if (Status bad = check_options(options, origin)) return *bad;
  const bool closed = is_watertight(mesh);
  if (!closed && !(options.thickness > 0)) {
    return refuse(origin, "is not closed (some edges do not join exactly two triangles), so it is read as a wall "
                          "of the given thickness; give a thickness > 0, or close the mesh");
  }
  // A shell's surface lies half its thickness off the mesh; a solid's is the mesh.
  const float half = closed ? 0.0f : options.thickness / 2;
  const Aabb mesh_bounds = used_vertex_bounds(mesh);
  auto grid = plan_grid(mesh_bounds, options, half, origin);
  if (!grid) return grid.error();
  const Grid& g = *grid;

  // Nodes beyond the band never get an exact value: they start at the cap.
  const float cap = options.band + half;
  std::vector<float> values(g.nodes(), cap);
  for (const auto& t : mesh.triangles) {
    lower_to_triangle(g, reach_of(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]), cap, values);
  }
  if (closed) {
    apply_sign(g, mesh, values);
  } else {
    for (float& v : values) v -= half;
  }

  MeshSdf sdf;
  sdf.origin_ = g.origin;
  sdf.voxel_ = g.voxel;
  sdf.inv_voxel_ = 1 / g.voxel;
  sdf.band_ = options.band;
  sdf.nx_ = g.n[0];
  sdf.ny_ = g.n[1];
  sdf.nz_ = g.n[2];
  sdf.values_ = std::move(values);
  sdf.bounds_ = mesh_bounds.grown(half);
  sdf.watertight_ = closed;
  return sdf;
}

float MeshSdf::distance(Vec3 p) const {
  const float gx = (p.x - origin_.x) * inv_voxel_;
  const float gy = (p.y - origin_.y) * inv_voxel_;
  const float gz = (p.z - origin_.z) * inv_voxel_;
  const float mx = float(nx_ - 1), my = float(ny_ - 1), mz = float(nz_ - 1);
  // Written so that a NaN coordinate takes the outside branch.
  if (!(gx >= 0 && gx <= mx && gy >= 0 && gy <= my && gz >= 0 && gz <= mz)) {
    if (std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z)) return std::numeric_limits<float>::quiet_NaN();
    auto excess = [](float g, float m) { return g < 0 ? -g : (g > m ? g - m : 0.0f); };
    const float ex = excess(gx, mx), ey = excess(gy, my), ez = excess(gz, mz);
    return std::sqrt(ex * ex + ey * ey + ez * ez) * voxel_ + band_;
  }
  // The cell's low corner; on a far face it is the last cell, at weight 1.
  const int i = std::min(int(gx), nx_ - 2), j = std::min(int(gy), ny_ - 2), k = std::min(int(gz), nz_ - 2);
  const float fx = gx - float(i), fy = gy - float(j), fz = gz - float(k);
  const std::size_t sx = 1, sy = std::size_t(nx_), sz = std::size_t(nx_) * std::size_t(ny_);
  const float* v = values_.data() + std::size_t(i) + sy * std::size_t(j) + sz * std::size_t(k);
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  const float x00 = lerp(v[0], v[sx], fx), x10 = lerp(v[sy], v[sy + sx], fx);
  const float x01 = lerp(v[sz], v[sz + sx], fx), x11 = lerp(v[sz + sy], v[sz + sy + sx], fx);
  return lerp(lerp(x00, x10, fy), lerp(x01, x11, fy), fz);
}

}  // namespace wisp
