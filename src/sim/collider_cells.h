#pragma once
// Collision culling with the spatial grid (part of the grid stage): after the
// particles are sorted, each collider marks the occupied cells its band
// touches, with one distance query per cell, and the boundary and collide
// passes visit only the particles of marked cells, testing each against only
// the colliders that marked its cell.

#include <cstdint>

#include "sim/world_state.h"

namespace wisp {

void mark_collider_cells(WorldState& w);

// Calls f(i, mask) for every particle i in a marked cell, in parallel; each
// particle once, so f may write that particle's state.
template <class F>
void for_marked_particles(const WorldState& w, F&& f) {
  const ColliderCells& cc = w.collider_cells;
  const auto cells = static_cast<int64_t>(cc.marked.size());
#pragma omp parallel for schedule(dynamic, 16)
  for (int64_t k = 0; k < cells; ++k) {
    const uint32_t c = cc.marked[static_cast<std::size_t>(k)];
    const uint64_t mask = cc.mask[c];
    for (uint32_t i = w.grid.begin[c]; i < w.grid.end[c]; ++i) f(i, mask);
  }
}

// Whether bit c of a cell's mask names collider c.
inline bool collider_marked(uint64_t mask, std::size_t c) {
  return (mask >> (c < kLastColliderBit ? c : kLastColliderBit)) & 1u;
}

}  // namespace wisp
