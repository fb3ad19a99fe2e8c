#include "sim/collider_cells.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace wisp {
namespace {

struct CellBox {
  int32_t lo[3], hi[3];  // inclusive cell ranges
  bool empty = false;
};

// The cells of the grid that a world box overlaps.
CellBox cells_of(const Grid& g, const Aabb& b) {
  CellBox r;
  for (int a = 0; a < 3; ++a) {
    const double lo = (static_cast<double>(b.lo[a]) - g.origin[a]) * g.inv_cell - g.base[a];
    const double hi = (static_cast<double>(b.hi[a]) - g.origin[a]) * g.inv_cell - g.base[a];
    if (hi < 0 || lo >= g.dims[a]) r.empty = true;
    r.lo[a] = static_cast<int32_t>(std::clamp(std::floor(lo), 0.0, static_cast<double>(g.dims[a] - 1)));
    r.hi[a] = static_cast<int32_t>(std::clamp(std::floor(hi), 0.0, static_cast<double>(g.dims[a] - 1)));
  }
  return r;
}

Vec3 cell_center(const Grid& g, int32_t i, int32_t j, int32_t k) {
  return {static_cast<float>(g.origin[0] + (i + g.base[0] + 0.5) * g.cell),
          static_cast<float>(g.origin[1] + (j + g.base[1] + 0.5) * g.cell),
          static_cast<float>(g.origin[2] + (k + g.base[2] + 0.5) * g.cell)};
}

// One query per occupied cell of the collider's bounds: the cell can hold a
// particle within `band` of the surface only if its centre is within band
// plus half its diagonal (the distance is 1-Lipschitz, or less).
uint64_t mark_one(WorldState& w, const Collider& c, uint64_t bit, float band) {
  const Grid& g = w.grid;
  const CellBox r = cells_of(g, c.bounds.grown(band));
  if (r.empty) return 0;
  const float reach = band + 0.5f * std::sqrt(3.0f) * g.cell;
  std::vector<uint64_t>& mask = w.collider_cells.mask;
  uint64_t queries = 0;
#pragma omp parallel for schedule(static) collapse(2) reduction(+ : queries)
  for (int32_t k = r.lo[2]; k <= r.hi[2]; ++k) {
    for (int32_t j = r.lo[1]; j <= r.hi[1]; ++j) {
      for (int32_t i = r.lo[0]; i <= r.hi[0]; ++i) {
        const std::size_t cell = g.linear(i, j, k);
        if (g.begin[cell] == g.end[cell]) continue;
        if (owns_cell(w, i, j, k)) ++queries;
        if (c.distance(cell_center(g, i, j, k)) < reach) mask[cell] |= bit;
      }
    }
  }
  return queries;
}

// The domain's walls: cells within band of any wall face.
void mark_walls(WorldState& w, float band) {
  const Grid& g = w.grid;
  const DomainDef& d = w.scene.domain;
  std::vector<uint64_t>& mask = w.collider_cells.mask;
  const uint64_t bit = uint64_t{1} << kWallBit;
#pragma omp parallel for schedule(static) collapse(2)
  for (int32_t k = 0; k < g.dims[2]; ++k) {
    for (int32_t j = 0; j < g.dims[1]; ++j) {
      for (int32_t i = 0; i < g.dims[0]; ++i) {
        const int32_t idx[3] = {i, j, k};
        bool near = false;
        for (int a = 0; a < 3; ++a) {
          const double lo = g.origin[a] + static_cast<double>(idx[a] + g.base[a]) * g.cell, hi = lo + g.cell;
          near = near || lo < static_cast<double>(d.wall_lo(a)) + band || hi > static_cast<double>(d.wall_hi(a)) - band;
        }
        if (near) mask[g.linear(i, j, k)] |= bit;
      }
    }
  }
}

}  // namespace

void mark_collider_cells(WorldState& w) {
  ColliderCells& cc = w.collider_cells;
  cc.marked.clear();
  const bool closed = w.scene.domain.any_wall();
  if (w.colliders.empty() && !closed) return;
  const std::size_t cells = w.grid.cell_count();
  cc.mask.assign(cells, 0);
  const float band = collision_band(w.scene.solver);
  uint64_t queries = 0;
  for (std::size_t c = 0; c < w.colliders.size(); ++c) {
    queries += mark_one(w, w.colliders[c], uint64_t{1} << std::min<std::size_t>(c, kLastColliderBit), band);
  }
  if (closed) mark_walls(w, band);
  uint64_t tested = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    if (cc.mask[c] == 0 || w.grid.begin[c] == w.grid.end[c]) continue;
    cc.marked.push_back(static_cast<uint32_t>(c));
    if (!owns_cell(w, c)) continue;
    tested += static_cast<uint64_t>(w.grid.end[c] - w.grid.begin[c]) *
              static_cast<uint64_t>(std::popcount(cc.mask[c] & ~(uint64_t{1} << kWallBit)));
  }
  cc.tests += queries + tested;
  cc.unculled += static_cast<uint64_t>(w.own_end - w.own_begin) * w.colliders.size();
}

}  // namespace wisp
