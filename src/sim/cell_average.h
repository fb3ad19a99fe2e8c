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
struct NeighbourCount;
struct PassPart;

// Each cell's means of position, velocity and temperature; then each owned
// particle's density from them (those `part` takes), with its neighbour
// counts; the forces from the means of the density pass's values.
void cell_means(WorldState& w);
NeighbourCount cell_average_density(WorldState& w, PassPart part);
void cell_average_forces(WorldState& w);

}  // namespace wisp
