// Stage: spatial grid. Sorts the particles by cell and rebuilds the cell ranges;
// the particle set is fixed from here to retirement, so the step scratch is sized here.
#include <omp.h>

#include "sim/stages.h"
#include "sim/world_state.h"

namespace wisp {

void build_grid(WorldState& w) {
  build_grid(w.particles, w.kernel.support, w.grid, w.grid_scratch);
  w.scratch.resize(w.particles.size(), omp_get_max_threads());
}

void record_neighbours(WorldState& w, uint64_t sum, uint32_t max) {
  w.neighbour_sum = sum;
  w.neighbour_max = max;
  w.neighbour_particles = w.particles.size();
}

}  // namespace wisp
