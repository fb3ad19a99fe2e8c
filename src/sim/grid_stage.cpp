// Stage: spatial grid. Sorts the particles by cell and rebuilds the cell ranges;
// the particle set is fixed from here to retirement, so the step scratch is sized here.
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <span>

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
}

void record_neighbours(WorldState& w, uint64_t sum, uint32_t max) {
  w.neighbour_sum = sum;
  w.neighbour_max = max;
  w.neighbour_particles = w.own_end - w.own_begin;
}

void refresh_ghosts(WorldState& w, std::initializer_list<float*> values) {
  if (w.part) w.part->refresh_ghosts(w, std::span<float* const>(values.begin(), values.size()));
}

void drop_ghosts(WorldState& w) {
  const uint32_t lo = w.own_begin, hi = w.own_end;
  const std::size_t n = w.particles.size();
  if (lo == 0 && hi == n) return;
  w.particles.keep_range(lo, hi);
  drop_ghost_buffers(w);  // before own_begin moves
  // The step scratch the later stages read, moved with the particles.
  auto shift = [lo, hi](auto& v, std::size_t per) {
    if (v.size() < per * hi) return;
    std::move(v.begin() + static_cast<std::ptrdiff_t>(per * lo), v.begin() + static_cast<std::ptrdiff_t>(per * hi),
              v.begin());
    v.resize(per * (hi - lo));
  };
  StepScratch& s = w.scratch;
  for (auto* v : {&s.ax, &s.ay, &s.az, &s.dtemp, &s.wx, &s.wy, &s.wz, &s.wmag, &s.inv_delta, &s.p_d2, &s.alpha,
                  &s.bdelta, &s.bgx, &s.bgy, &s.bgz, &s.bgv}) {
    shift(*v, 1);
  }
  for (auto& v : s.dfraction) shift(v, 1);
  shift(s.takes, kTakeSlots);
  shift(w.grid_scratch.keys, 1);
  s.keep.resize(hi - lo);  // sized to the particles, as the step sized it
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
