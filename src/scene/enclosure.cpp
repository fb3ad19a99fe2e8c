#include "scene/enclosure.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <fmt/format.h>

#include "colliders/collider.h"
#include "sim/air.h"
#include "sim/emitter_shapes.h"

namespace wisp {

Status check_emitters_reach_an_outflow(const CompiledScene& compiled, std::string_view origin) {
  const SceneDef& s = compiled.def();
  if (!s.ambient.air) return std::nullopt;
  const bool continuous = std::any_of(s.emitters.begin(), s.emitters.end(),
                                      [](const EmitterDef& e) { return e.mode == EmitMode::continuous; });
  if (!continuous) return std::nullopt;
  const DomainDef& d = s.domain;
  const float h = s.solver.particle_spacing;
  int n[3];
  double points = 1;
  for (int a = 0; a < 3; ++a) {
    n[a] = air_lattice_count(d.max[a] - d.min[a], h);
    points *= n[a];
  }
  if (points > double(std::size_t{64} << 20)) return std::nullopt;

  std::vector<Collider> walls;
  for (std::size_t c = 0; c < s.colliders.size(); ++c) {
    const ColliderDef& def = s.colliders[c];
    Collider k = make_collider(def, compiled.solid(c));
    if (k.moves || def.material.porosity > 0) continue;
    walls.push_back(std::move(k));
  }
  // The air fill's lattice (sim/air.h), point by point.
  auto index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n[0]) + static_cast<std::size_t>(i);
  };
  // Each point's state, found when first asked: free or taken (kept for
  // every emitter's flood), and whether this emitter's flood reached it.
  enum : uint8_t { kUnknown, kFree, kTaken };
  std::vector<uint8_t> state(static_cast<std::size_t>(points), kUnknown), reached;
  auto free_at = [&](int i, int j, int k) {
    uint8_t& st = state[index(i, j, k)];
    if (st == kUnknown) st = air_point_taken(walls, air_lattice_point(d, h, i, j, k), h) ? kTaken : kFree;
    return st == kFree;
  };
  // A point in the outermost layer on an outflow face lets air out.
  auto leaves = [&](const int c[3]) {
    for (int a = 0; a < 3; ++a) {
      for (int hi = 0; hi < 2; ++hi) {
        const int f = 2 * a + hi;
        const bool sink = !d.is_wall(f) && d.face_type(f) != FaceType::inflow;
        if (sink && c[a] == (hi ? n[a] - 1 : 0)) return true;
      }
    }
    return false;
  };

  std::vector<Vec3> seeds;
  std::vector<uint32_t> queue;
  for (std::size_t e = 0; e < s.emitters.size(); ++e) {
    const EmitterDef& em = s.emitters[e];
    if (em.mode != EmitMode::continuous) continue;
    lattice_points(em.shape, h, seeds);
    if (seeds.empty()) seeds.push_back(em.shape.center);
    reached.assign(state.size(), 0);
    queue.clear();
    bool out = false;
    for (const Vec3& p : seeds) {
      int c[3];
      for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>(std::floor((p[a] - d.min[a]) / h)), 0, n[a] - 1);
      const std::size_t v = index(c[0], c[1], c[2]);
      if (reached[v] || !free_at(c[0], c[1], c[2])) continue;
      reached[v] = 1;
      queue.push_back(static_cast<uint32_t>(v));
    }
    // An emitter all inside solids makes no air to push: nothing to check.
    if (queue.empty()) continue;
    for (std::size_t q = 0; q < queue.size() && !out; ++q) {
      const uint32_t v = queue[q];
      int c[3] = {static_cast<int>(v % static_cast<uint32_t>(n[0])),
                  static_cast<int>(v / static_cast<uint32_t>(n[0]) % static_cast<uint32_t>(n[1])),
                  static_cast<int>(v / (static_cast<uint32_t>(n[0]) * static_cast<uint32_t>(n[1])))};
      if (leaves(c)) out = true;
      for (int a = 0; a < 3 && !out; ++a) {
        for (int step : {-1, 1}) {
          int m[3] = {c[0], c[1], c[2]};
          m[a] += step;
          if (m[a] < 0 || m[a] >= n[a]) continue;
          const std::size_t w = index(m[0], m[1], m[2]);
          if (reached[w] || !free_at(m[0], m[1], m[2])) continue;
          reached[w] = 1;
          queue.push_back(static_cast<uint32_t>(w));
        }
      }
    }
    if (!out) {
      return Error{Error::Kind::invalid_input, fmt::format("{}: /emitters/{}", origin, e),
                   fmt::format("a continuous emitter in air mode inside a space the colliders close ({:.3g} m^3 of "
                               "air round it, no way out to an outflow face): the air is incompressible and the gas "
                               "it adds has nowhere to go; open the container, make a collider porous, or add an "
                               "outflow face it can reach",
                               static_cast<double>(queue.size()) * h * h * h)};
    }
  }
  return std::nullopt;
}

}  // namespace wisp
