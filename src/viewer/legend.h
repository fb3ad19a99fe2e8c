#pragma once
// The colour legend of a scalar mode: the ramp as a bar, its range below.

#include "viewer/particle_colors.h"

namespace wisp::viewer {

void draw_legend(ColorMode mode, Range range);

}  // namespace wisp::viewer
