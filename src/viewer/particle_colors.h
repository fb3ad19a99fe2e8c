#pragma once
// What colours the particles: their composition (the smoke's own colour and
// how much aerosol it carries) or one scalar field through a colour ramp, the
// same ramp the legend in the panel shows. The scalar fields come from the
// particle registry: every float attribute a frame file holds, and the speed.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "viewer/snapshot.h"
#include "wisp/vec3.h"

namespace wisp::viewer {

// A colour mode by name: "composition", or the name of a snapshot's scalar
// field ("speed", "temperature", "Y_air", ...).
using ColorMode = std::string;

// The modes every scene offers, first in the colour-by list in this order,
// and the ones `wisp view --color` takes.
constexpr std::array<std::string_view, 5> kBasicColorModes = {"composition", "temperature", "age", "speed", "density"};

// One of kBasicColorModes, or nothing.
std::optional<ColorMode> parse_color_mode(std::string_view name);
// The colour-by list for a snapshot: kBasicColorModes, then its other
// scalar fields in registry order.
std::vector<std::string_view> color_modes(const Snapshot& s);

// t in 0..1 to linear RGB: dark blue through cyan, green and yellow to red.
Vec3 ramp(float t);

// What the legend shows of a scalar mode.
struct Legend {
  bool scalar = false;  // false for composition (no ramp to show)
  Range range;          // the scalar's range the ramp spans
  std::string unit;     // the field's, from the registry
};

// Per-particle RGBA8 for `mode` into `out` (reusing its storage), and the
// legend. A mode the snapshot has no field for colours by composition.
void particle_colors(const Snapshot& s, std::string_view mode, std::vector<uint32_t>& out, Legend& legend);

}  // namespace wisp::viewer
