#pragma once
// Air mode (ambient.air): the domain's free volume is filled with particles of
// the composition "air" at the solver's spacing, and smoke and air are one
// fluid of several compositions. Gravity acts on every particle, and so does
// the still ambient's hydrostatic pressure gradient, applied as an exact
// background field (physics/buoyancy.h) rather than through the particles'
// sums; the pressure solver finds the pressure the flow adds to it. A
// particle's volume is fixed (incompressible, number-density SPH), so its
// mass follows its gas's density at its temperature.

#include <cstdint>
#include <span>
#include <vector>

#include "wisp/scene.h"
#include "wisp/vec3.h"

namespace wisp {

struct WorldState;
struct Collider;

// The air fill's lattice: along each axis, the domain's extent in whole
// spacings, point i at (i + 1/2) spacings from the min face.
int air_lattice_count(float extent, float spacing);
// Half a spacing past the lattice's last point along `axis`: the domain's
// max there, less what is left of its extent after whole spacings.
inline float air_lattice_end(const DomainDef& d, float spacing, int axis) {
  return d.min[axis] + static_cast<float>(air_lattice_count(d.max[axis] - d.min[axis], spacing)) * spacing;
}
inline Vec3 air_lattice_point(const DomainDef& d, float spacing, int i, int j, int k) {
  return {d.min.x + (static_cast<float>(i) + 0.5f) * spacing, d.min.y + (static_cast<float>(j) + 0.5f) * spacing,
          d.min.z + (static_cast<float>(k) + 0.5f) * spacing};
}
// The fill lattice's indices along each axis, [lo, hi), from the first
// point half a spacing inside the min face; open faces add their buffers'
// layers beyond them.
void air_lattice_range(const WorldState& w, int lo[3], int hi[3]);
// Whether a collider takes lattice point x from the air: the colliders keep
// particles half a spacing out of their solids.
bool air_point_taken(std::span<const Collider> colliders, Vec3 x, float spacing);

// Fills the domain (and the buffer layers beyond its open faces) with air
// particles at rest, leaving out the colliders' solids. Spread over
// processes, each keeps a run of them in turn, so that their runs in process
// order are the whole fill.
void fill_air(WorldState& w);
// Air particles at `points` moving at v (inflow layers), appended after the
// particles there were; returns how many (fewer at solver.max_particles).
std::size_t add_air(WorldState& w, std::span<const Vec3> points, Vec3 v);
// Removes the air particles inside an emitter's shape, before a burst fills it.
void clear_air_in(WorldState& w, const ShapeDef& shape);
// The points a burst of `shape` fills in air mode: the air fill's lattice
// points in the volume clear_air_in empties, less those a collider takes
// (air_point_taken), so that the burst stands where the air stood. Its own
// lattice (emitter_shapes.h) is centred on the shape: off the air's by half a
// spacing, its particles stood half a spacing from the air's at its faces,
// compressed by a quarter. The points a collider takes go to `taken`.
void air_burst_points(const WorldState& w, const ShapeDef& shape, std::vector<Vec3>& out, std::vector<Vec3>& taken);
// Each particle's mass from its gas at its temperature (part of the integrate stage).
void update_air_mass(WorldState& w);
// A smoke particle at the end of its lifetime becomes air: it drops its
// aerosol (counted as retired) and keeps its gas and heat. Its molar mass and
// loading are left to update_mixture_state().
void turn_into_air(WorldState& w, uint32_t i);

// Air particles live as long as the run.
constexpr float kAirLifetime = 3.0e38f;

}  // namespace wisp
