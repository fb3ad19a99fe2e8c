#pragma once
// Air mode's rules at load time (ambient.air; docs/scene-format.md, "Air
// mode"). The models that stand in for the air (buoyancy as an explicit
// force, drag toward the wind, entrainment) are off, since the air's particles
// now do what they modelled; a scene that sets their keys is refused, saying
// why. Gas cannot be added to a closed box of incompressible air, nor blown
// into one, so those scenes are refused too.

#include "scene/json_reader.h"
#include "wisp/scene.h"

namespace wisp {

// The composition the domain is filled with: the ambient air at its
// temperature, with no aerosol.
CompositionDef ambient_air_composition(const AmbientDef& ambient, const SolverDef& solver);

// Checks the sections against each other for air mode (and inflow faces
// outside it), and sets what air mode implies: no drag or entrainment, and
// the dfsph pressure solver unless the scene chose one.
void resolve_air_mode(const Json& scene, SceneDef& s);

}  // namespace wisp
