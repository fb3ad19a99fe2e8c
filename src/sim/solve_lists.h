#pragma once
// The neighbour loop of the dfsph solves. pair_loop.h searches the grid again
// in every pass; a solve makes five or more passes over the same positions
// (the two solves of a step do not move particles), so here the first pass of
// a step keeps each thread's lists, padded as the search pads them, and every
// later pass walks them. The lists are the search's own, index for index, so
// the sums, and the results, are bit for bit those of searching again.

#include <cstdint>
#include <vector>

#include "sim/pair_loop.h"
#include "sim/world_state.h"

namespace wisp {

// Calls body(i, list, padded) for particles lo..hi-1 that `part` takes, with
// i's neighbours (i included), padded to whole lanes with i. Walks the
// thread's kept lists when they are of this step's solves and of this range;
// otherwise searches, and keeps what it found (with reuse_lists) for every
// particle of the range, taken or not, so a later pass can walk them.
template <class Body>
[[gnu::always_inline]] inline void for_solve_neighbours(const WorldState& w, SolveLists& kept, uint32_t lo,
                                                        uint32_t hi, std::vector<uint32_t>& nbr, Body&& body,
                                                        PassPart part = {}) {
  const DfsphScratch& d = w.scratch.dfsph;
  if (d.reuse_lists && kept.epoch == d.epoch && kept.lo == lo && kept.hi == hi) {
    const uint32_t* list = kept.list.data();
    for (uint32_t i = lo; i < hi; ++i) {
      const uint32_t padded = kept.padded[i - lo];
      if (part.takes(i)) body(i, list, padded);
      list += padded;
    }
    return;
  }
  const float* x = w.particles.f32(w.particles.core().x).data();
  const float* y = w.particles.f32(w.particles.core().y).data();
  const float* z = w.particles.f32(w.particles.core().z).data();
  if (!d.reuse_lists) {
    for_range_and_neighbours(
        w, x, y, z, lo, hi, nbr,
        [&](uint32_t i, const uint32_t* list, uint32_t, uint32_t padded) __attribute__((always_inline)) {
          body(i, list, padded);
        },
        part);
    return;
  }
  // Capacity is kept from step to step, so once warm this allocates nothing.
  kept.list.clear();
  kept.padded.resize(hi - lo);
  for_range_and_neighbours(w, x, y, z, lo, hi, nbr,
                           [&](uint32_t i, const uint32_t* list, uint32_t, uint32_t padded)
                               __attribute__((always_inline)) {
                             if (part.takes(i)) body(i, list, padded);
                             kept.list.insert(kept.list.end(), list, list + padded);
                             kept.padded[i - lo] = padded;
                           });
  kept.lo = lo;
  kept.hi = hi;
  kept.epoch = d.epoch;
}

}  // namespace wisp
