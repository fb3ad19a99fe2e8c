#pragma once
// The colour legend of a scalar mode: the ramp as a bar, its range below
// in the field's unit.

#include "viewer/particle_colors.h"

namespace wisp::viewer {

void draw_legend(const Legend& legend);

}  // namespace wisp::viewer
