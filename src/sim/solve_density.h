#pragma once
// The number density the dfsph solves correct, with cell averages.
//
// With cell averages the density stage's number density is of the cells'
// means, while the solves sum over particles: next to a wall a particle's own
// cell, cut by the wall, has its mean closer to it than its particles are,
// and the wall's share is added on top, so a lattice at rest stood up to 31 %
// over its rest density there. The solves took that for compression to undo
// within the step, and a closed box full of smoke blew up in its first steps.
// So they correct their own sum over the particles, as exact mode's density
// stage sums it, found once a step (the particles do not move between the
// two solves). In exact mode the density stage's is that sum already.

#include "sim/world_state.h"

namespace wisp {

// With cell averages, sets DfsphScratch::delta to each particle's number
// density summed over particles (the walls' share included), as the first
// pass of the step's solves, which keeps its lists for the passes after it
// (sim/solve_lists.h). Otherwise does nothing, and leaves it empty.
void find_solve_number_density(WorldState& w);

}  // namespace wisp
