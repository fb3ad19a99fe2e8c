#pragma once
// Air mode's last load-time check, once the colliders are built: a
// continuous emitter adds gas, which the incompressible air must make room
// for by leaving through an outflow face. One inside a container sealed by
// colliders cannot; the run would pack the container until it blew up.

#include <string_view>

#include "wisp/compiled_scene.h"
#include "wisp/error.h"

namespace wisp {

// Refuses (invalid_input, naming origin: /emitters/k) a continuous emitter
// in air mode from which no path through the air leads to an outflow face:
// the air's lattice (the solver's spacing, as the air fill makes it),
// flooded from the emitter's points through the points the still, solid
// colliders leave free. Porous or moving colliders are taken as open; a
// domain of more than 64M lattice points is not checked.
Status check_emitters_reach_an_outflow(const CompiledScene& scene, std::string_view origin);

}  // namespace wisp
