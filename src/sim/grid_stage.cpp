// Stage: spatial grid. Sorts the particles by cell and rebuilds the cell ranges.
#include "sim/stages.h"
#include "sim/world_state.h"

namespace wisp {

void build_grid(WorldState& w) { build_grid(w.particles, w.kernel.support, w.grid, w.grid_scratch); }

}  // namespace wisp
