// Stage: spatial grid. Sorts the particles by cell and rebuilds the cell ranges;
// the particle set is fixed from here to retirement, so the step scratch is sized here.
#include <omp.h>

#include <algorithm>
#include <cstdint>

#include "sim/stages.h"
#include "sim/world_state.h"

namespace wisp {

void build_grid(WorldState& w) {
  // Spread over processes, right after the exchange (World::update between
  // steps, after a hand edit, sees this process's particles as the whole).
  const bool spread = w.part && w.sequence.size() == w.particles.size();
  build_grid(w.particles, w.kernel.support, w.grid, w.grid_scratch, spread ? &w.frame : nullptr,
             spread ? w.sequence.data() : nullptr);
  w.scratch.resize(w.particles.size(), omp_get_max_threads());
  const std::vector<uint32_t>& keys = w.grid_scratch.keys;
  if (!spread) {
    w.own_key_lo = 0;
    w.own_key_hi = UINT64_MAX;
    w.far_ghost.clear();
    w.own_begin = 0;
    w.own_end = static_cast<uint32_t>(keys.size());
    return;
  }
  // Sorted by key, the owned particles are one run between the ghosts.
  auto at = [&keys](uint64_t key) {
    return static_cast<uint32_t>(std::lower_bound(keys.begin(), keys.end(), key) - keys.begin());
  };
  w.own_begin = at(w.own_key_lo);
  w.own_end = w.own_key_hi > UINT32_MAX ? static_cast<uint32_t>(keys.size()) : at(w.own_key_hi);
  // The ghosts no owned cell touches: the density pass leaves them out.
  const Grid& g = w.grid;
  w.far_ghost.assign(w.particles.size(), 0);
#pragma omp parallel for schedule(static) collapse(2)
  for (int32_t k = 0; k < g.dims[2]; ++k) {
    for (int32_t j = 0; j < g.dims[1]; ++j) {
      for (int32_t i = 0; i < g.dims[0]; ++i) {
        const std::size_t c = g.linear(i, j, k);
        if (g.begin[c] == g.end[c] || owns_cell(w, i, j, k)) continue;
        bool near = false;
        for (int32_t dk = -1; dk <= 1 && !near; ++dk) {
          for (int32_t dj = -1; dj <= 1 && !near; ++dj) {
            for (int32_t di = -1; di <= 1 && !near; ++di) {
              const int32_t a = i + di, b = j + dj, e = k + dk;
              near = a >= 0 && b >= 0 && e >= 0 && a < g.dims[0] && b < g.dims[1] && e < g.dims[2] &&
                     owns_cell(w, a, b, e);
            }
          }
        }
        if (!near) std::fill(w.far_ghost.begin() + g.begin[c], w.far_ghost.begin() + g.end[c], uint8_t{1});
      }
    }
  }
}

void record_neighbours(WorldState& w, uint64_t sum, uint32_t max) {
  w.neighbour_sum = sum;
  w.neighbour_max = max;
  w.neighbour_particles = w.own_end - w.own_begin;
}

void drop_ghosts(WorldState& w) {
  const uint32_t lo = w.own_begin, hi = w.own_end;
  const std::size_t n = w.particles.size();
  if (lo == 0 && hi == n) return;
  std::vector<uint8_t>& keep = w.scratch.keep;
  keep.assign(n, 0);
  std::fill(keep.begin() + lo, keep.begin() + hi, uint8_t{1});
  w.particles.compact(keep);
  // The step scratch the later stages read, moved with the particles.
  auto shift = [lo, hi](auto& v, std::size_t per) {
    if (v.size() < per * hi) return;
    std::move(v.begin() + static_cast<std::ptrdiff_t>(per * lo), v.begin() + static_cast<std::ptrdiff_t>(per * hi),
              v.begin());
    v.resize(per * (hi - lo));
  };
  StepScratch& s = w.scratch;
  for (auto* v : {&s.ax, &s.ay, &s.az, &s.dtemp, &s.wx, &s.wy, &s.wz, &s.wmag, &s.inv_delta, &s.p_d2, &s.alpha,
                  &s.bdelta, &s.bgx, &s.bgy, &s.bgz}) {
    shift(*v, 1);
  }
  for (auto& v : s.dfraction) shift(v, 1);
  shift(s.takes, kTakeSlots);
  shift(w.grid_scratch.keys, 1);
  keep.resize(hi - lo);
  // The cells of ghosts hold none now.
  const uint32_t count = hi - lo;
  for (std::size_t c = 0; c < w.grid.begin.size(); ++c) {
    w.grid.begin[c] = std::clamp(w.grid.begin[c], lo, hi) - lo;
    w.grid.end[c] = std::clamp(w.grid.end[c], lo, hi) - lo;
  }
  w.own_begin = 0;
  w.own_end = count;
}

}  // namespace wisp
