#pragma once
// The loop every exact pair pass shares: each thread takes one contiguous run
// of sorted particles (schedule(static)), and for each particle gathers its
// neighbours into the thread's buffer, padded to whole lanes (pair_terms.h).

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "sim/neighbour_gather.h"
#include "sim/pair_terms.h"
#include "sim/stages.h"
#include "sim/world_state.h"

namespace wisp {

// Calls body(i, list, count, padded) for every particle i; list[0, count) are
// its neighbours (i included), list[count, padded) is padding with i. Each
// pass searches the grid again: keeping the density pass's lists (2 bytes a
// neighbour) for the later passes measured slower, and took the world from
// 111 to 199 bytes per particle (docs/performance.md).
template <class Body>
void for_each_particle_and_neighbours(WorldState& w, const float* x, const float* y, const float* z, Body&& body) {
  const auto n = static_cast<uint32_t>(w.particles.size());
  const float r2 = w.kernel.support2;
#pragma omp parallel
  {
    std::vector<uint32_t>& nbr = w.scratch.neighbours[static_cast<std::size_t>(omp_get_thread_num())];
    NeighbourQuery query(w.grid, w.grid_scratch, x, y, z, r2);
#pragma omp for schedule(static)
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t count = query.gather(i, nbr);
      const uint32_t padded = pad_to_lanes(nbr.data(), count, i);
      body(i, nbr.data(), count, padded);
    }
  }
}

// As above, and keeps the neighbour statistics (the density pass's).
template <class Body>
void for_each_particle_counting(WorldState& w, const float* x, const float* y, const float* z, Body&& body) {
  const auto n = static_cast<uint32_t>(w.particles.size());
  const float r2 = w.kernel.support2;
  uint64_t nsum = 0;
  uint32_t nmax = 0;
#pragma omp parallel reduction(+ : nsum) reduction(max : nmax)
  {
    std::vector<uint32_t>& nbr = w.scratch.neighbours[static_cast<std::size_t>(omp_get_thread_num())];
    NeighbourQuery query(w.grid, w.grid_scratch, x, y, z, r2);
#pragma omp for schedule(static)
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t count = query.gather(i, nbr);
      body(i, nbr.data(), count, pad_to_lanes(nbr.data(), count, i));
      nsum += count;
      nmax = std::max(nmax, count);
    }
  }
  record_neighbours(w, nsum, nmax);
}

}  // namespace wisp
