#pragma once
// The neighbour loop of the dfsph solves. pair_loop.h searches the grid again
// in every pass; a solve makes five or more passes over the same positions
// (the two solves of a step do not move particles), so here the first pass of
// a step (the density stage's, or with cell averages the divergence solve's)
// keeps each thread's lists, padded as the search pads them, and every later
// pass walks them. The lists are the search's own, index for index, so the
// sums, and the results, are bit for bit those of searching again.

#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/pair_loop.h"
#include "sim/world_state.h"

namespace wisp {

// Grown by doubling as it filled, `list` held up to twice what it needed
// (the lists are most of what air mode holds per particle). Where it holds
// more than half as much again as it needs, it is copied into one with an
// eighth more room than it holds, so that the next steps' lists fit in it
// as the flow changes; otherwise it is left as it is (reserving that room
// whenever the lists grew a little copied them every step).
inline void keep_room(std::vector<uint32_t>& list) {
  const std::size_t room = list.size() + list.size() / 8;
  if (list.capacity() > list.size() + list.size() / 2) {
    std::vector<uint32_t> fitted;
    fitted.reserve(room);
    fitted.assign(list.begin(), list.end());
    list.swap(fitted);
  }
}

// Calls body(i, list, count, padded) for particles lo..hi-1 that `part`
// takes, as for_range_and_neighbours does: list[0, count) are i's neighbours
// (i included), list[count, padded) padding with i.
template <class Body>
[[gnu::always_inline]] inline void search_neighbours(const WorldState& w, uint32_t lo, uint32_t hi,
                                                     std::vector<uint32_t>& nbr, Body&& body, PassPart part = {}) {
  const float* x = w.particles.f32(w.particles.core().x).data();
  const float* y = w.particles.f32(w.particles.core().y).data();
  const float* z = w.particles.f32(w.particles.core().z).data();
  for_range_and_neighbours(w, x, y, z, lo, hi, nbr, body, part);
}

// Marks every thread's kept lists stale, for a pass over particles that have
// moved since they were gathered: the next for_solve_neighbours searches.
inline void start_solve_lists(WorldState& w, int threads) {
  DfsphScratch& d = w.scratch.dfsph;
  if (d.lists.size() < static_cast<std::size_t>(threads)) d.lists.resize(static_cast<std::size_t>(threads));
  ++d.epoch;
}

// As search_neighbours, for the passes over the step's positions in dfsph
// mode (the density stage, the solves). Walks the thread's
// kept lists when they are of this step's solves and of this range;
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
      const uint32_t count = kept.count[i - lo];
      const uint32_t padded = (count + kLanes - 1) / kLanes * kLanes;  // as pad_to_lanes pads
      if (part.takes(i)) body(i, list, count, padded);
      list += padded;
    }
    return;
  }
  if (!d.reuse_lists) {
    search_neighbours(w, lo, hi, nbr, body, part);
    return;
  }
  const float* x = w.particles.f32(w.particles.core().x).data();
  const float* y = w.particles.f32(w.particles.core().y).data();
  const float* z = w.particles.f32(w.particles.core().z).data();
  // Capacity is kept from step to step (keep_room), so once warm this
  // allocates nothing unless the lists grow by more than an eighth.
  kept.list.clear();
  kept.count.resize(hi - lo);
  for_range_and_neighbours(w, x, y, z, lo, hi, nbr,
                           [&](uint32_t i, const uint32_t* list, uint32_t count, uint32_t padded)
                               __attribute__((always_inline)) {
                             if (part.takes(i)) body(i, list, count, padded);
                             kept.list.insert(kept.list.end(), list, list + padded);
                             kept.count[i - lo] = count;
                           });
  keep_room(kept.list);
  kept.lo = lo;
  kept.hi = hi;
  kept.epoch = d.epoch;
}

// The calling thread's kept lists.
inline SolveLists& thread_lists(WorldState& w) {
  return w.scratch.dfsph.lists[static_cast<std::size_t>(omp_get_thread_num())];
}

// Calls body(i, list, count, padded) for particles lo..hi-1, for a stage between the
// step's two dfsph solves (the forces, the exchange of species): the
// particles have not moved since the divergence solve kept its lists, so it
// walks them rather than searching again, with the same sums bit for bit.
// Without dfsph, or before any solve kept lists, it searches.
template <class Body>
[[gnu::always_inline]] inline void for_step_neighbours(WorldState& w, uint32_t lo, uint32_t hi,
                                                       std::vector<uint32_t>& nbr, Body&& body) {
  const DfsphScratch& d = w.scratch.dfsph;
  if (w.scene.solver.pressure_solver == PressureSolver::dfsph && d.epoch > 0 &&
      static_cast<std::size_t>(omp_get_thread_num()) < d.lists.size()) {
    for_solve_neighbours(w, thread_lists(w), lo, hi, nbr, body);
  } else {
    search_neighbours(w, lo, hi, nbr, body);
  }
}

}  // namespace wisp
