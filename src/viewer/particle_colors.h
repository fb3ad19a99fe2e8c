#pragma once
// What colours the particles: their composition (the smoke's own colour and
// how much aerosol it carries) or one scalar through a colour ramp, the same
// ramp the legend in the panel shows.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "viewer/snapshot.h"
#include "wisp/vec3.h"

namespace wisp::viewer {

enum class ColorMode : uint8_t { composition, temperature, age, speed, density };

constexpr std::array<std::string_view, 5> color_mode_names = {"composition", "temperature", "age", "speed", "density"};
constexpr std::array<std::string_view, 5> color_mode_units = {"", "K", "s", "m/s", "kg/m^3"};

std::optional<ColorMode> parse_color_mode(std::string_view name);
inline std::string_view name_of(ColorMode m) { return color_mode_names[static_cast<int>(m)]; }
// The snapshot scalar a mode shows; composition has none.
std::optional<Scalar> scalar_of(ColorMode m);

// t in 0..1 to linear RGB: dark blue through cyan, green and yellow to red.
Vec3 ramp(float t);

// Per-particle RGBA8 for `mode` into `out` (reusing its storage); `range`
// receives the scalar's range the ramp spans (left alone for composition).
void particle_colors(const Snapshot& s, ColorMode mode, std::vector<uint32_t>& out, Range& range);

}  // namespace wisp::viewer
