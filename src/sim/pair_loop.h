#pragma once
// The loop every exact pair pass shares. Each thread takes one contiguous run
// of the sorted particles, and for each particle gathers its neighbours into
// the thread's buffer, padded to whole lanes (pair_terms.h). A pass is a
// function over one thread's run, marked WISP_VECTOR_CLONES (core/simd.h),
// that calls for_range_and_neighbours with its pair loop; on_threads runs it
// on every thread. Each pass searches the grid again: keeping the density
// pass's lists (2 bytes a neighbour) for the later passes measured slower and
// took the world from 111 to 199 bytes per particle (docs/performance.md).
// In dfsph mode, whose solves make many passes over unmoved particles, the
// density pass keeps its lists for them (sim/solve_lists.h), and the forces
// and the exchange, which come between the two solves, walk them too.

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <utility>
#include <vector>

#include "core/simd.h"
#include "sim/partition.h"
#include "sim/neighbour_gather.h"
#include "sim/pair_terms.h"
#include "sim/world_state.h"

namespace wisp {

// Neighbour counts of a pass, for statistics.
struct NeighbourCount {
  uint64_t sum = 0;
  uint32_t max = 0;
};

// Which particles of its range a pass takes: all, or, in the two halves of
// pass_with_ghost_values below, those whose mark is `value`.
struct PassPart {
  const uint8_t* mark = nullptr;
  uint8_t value = 0;
  bool takes(uint32_t i) const { return mark == nullptr || mark[i] == value; }
};

// Calls body(i, list, count, padded) for particles lo..hi-1 that `part`
// takes; list[0, count) are the neighbours of i (i included),
// list[count, padded) is padding with i.
template <class Body>
[[gnu::always_inline]] inline NeighbourCount for_range_and_neighbours(const WorldState& w, const float* x,
                                                                      const float* y, const float* z, uint32_t lo,
                                                                      uint32_t hi, std::vector<uint32_t>& nbr,
                                                                      Body&& body, PassPart part = {}) {
  NeighbourQuery query(w.grid, w.grid_scratch, x, y, z, w.kernel.support2);
  NeighbourCount counted;
  for (uint32_t i = lo; i < hi; ++i) {
    if (!part.takes(i)) continue;
    const uint32_t count = query.gather(i, nbr);
    body(i, nbr.data(), count, pad_to_lanes(nbr.data(), count, i));
    if (i < w.own_begin || i >= w.own_end) continue;  // a ghost: another process counts it
    counted.sum += count;
    counted.max = std::max(counted.max, count);
  }
  return counted;
}

// Calls run(lo, hi, buffer) on every thread with its contiguous run of the
// particles [first, last) and its neighbour buffer; returns the neighbour
// counts summed.
template <class Run>
NeighbourCount on_threads(WorldState& w, uint32_t first, uint32_t last, Run&& run) {
  const auto n = static_cast<uint64_t>(last - first);
  uint64_t sum = 0;
  uint32_t most = 0;
#pragma omp parallel reduction(+ : sum) reduction(max : most)
  {
    const auto t = static_cast<uint64_t>(omp_get_thread_num()), nt = static_cast<uint64_t>(omp_get_num_threads());
    const NeighbourCount c = run(first + static_cast<uint32_t>(n * t / nt), first + static_cast<uint32_t>(n * (t + 1) / nt),
                                 w.scratch.neighbours[t]);
    sum += c.sum;
    most = std::max(most, c.max);
  }
  return {sum, most};
}

// Over every particle (of a single process: air mode's coarse level, which
// is not spread).
template <class Run>
NeighbourCount on_threads(WorldState& w, Run&& run) {
  return on_threads(w, 0, static_cast<uint32_t>(w.particles.size()), std::forward<Run>(run));
}

// Over the particles this process owns (all, in a single process): every
// pass of a spread simulation. What a ghost's pass would give, its owner's
// gives (sim/partition.h: refresh_ghosts).
template <class Run>
NeighbourCount on_owned(WorldState& w, Run&& run) {
  return on_threads(w, w.own_begin, w.own_end, std::forward<Run>(run));
}

// Runs pass(part) over the owned particles, after which the ghosts hold
// their owners' `values`. Spread over processes, in two halves: first over
// the owned particles other processes hold copies of, whose values are then
// sent on their way, then over the rest while they travel. A particle's
// result does not depend on the order a pass takes the particles in, so the
// bits are those of one pass. In a single process, one pass.
template <class Pass>
void pass_with_ghost_values(WorldState& w, std::initializer_list<float*> values, Pass&& pass) {
  if (w.part == nullptr) {
    pass(PassPart{});
    return;
  }
  const uint8_t* copied = w.part->copied(w).data();
  pass(PassPart{copied, 1});
  w.part->send_to_ghosts(w, std::span<float* const>(values.begin(), values.size()));
  pass(PassPart{copied, 0});
  w.part->take_from_owners();
}

}  // namespace wisp
