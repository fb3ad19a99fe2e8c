#pragma once
// The original design's approximation ("cell_average" neighbour mode): a
// particle interacts with one averaged particle per cell of the 27 around its
// own, placed at the cell's mean position with the cell's mean velocity,
// temperature, density and pressure, and a mass of count * m. Cost per particle
// is 27 kernel evaluations whatever the density; the pair terms are no longer
// exactly antisymmetric, so momentum is conserved only approximately
// (docs/validation.md measures how far this mode is from "exact").

namespace wisp {

struct WorldState;

void cell_average_density(WorldState& w);
void cell_average_forces(WorldState& w);

}  // namespace wisp
