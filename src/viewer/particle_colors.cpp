#include "viewer/particle_colors.h"

#include <algorithm>
#include <cmath>

namespace wisp::viewer {
namespace {

uint32_t pack(Vec3 c) {
  auto byte = [](float v) { return static_cast<uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return byte(c.x) | byte(c.y) << 8 | byte(c.z) << 16 | 255u << 24;
}

}  // namespace

std::optional<ColorMode> parse_color_mode(std::string_view name) {
  for (std::string_view m : kBasicColorModes) {
    if (m == name) return ColorMode(m);
  }
  return std::nullopt;
}

std::vector<std::string_view> color_modes(const Snapshot& s) {
  std::vector<std::string_view> modes(kBasicColorModes.begin(), kBasicColorModes.end());
  for (const ScalarField& f : s.scalars) {
    if (std::find(modes.begin(), modes.end(), f.name) == modes.end()) modes.push_back(f.name);
  }
  return modes;
}

Vec3 ramp(float t) {
  // Bright enough at both ends to stand out against the dark background.
  static constexpr std::array<Vec3, 5> stops = {Vec3{0.20f, 0.35f, 0.95f}, Vec3{0.15f, 0.80f, 0.90f},
                                                Vec3{0.45f, 0.90f, 0.35f}, Vec3{1.00f, 0.85f, 0.20f},
                                                Vec3{0.95f, 0.25f, 0.15f}};
  const float x = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * static_cast<float>(stops.size() - 1);
  const auto k = std::min(static_cast<std::size_t>(x), stops.size() - 2);
  const float f = x - static_cast<float>(k);
  return stops[k] + (stops[k + 1] - stops[k]) * f;
}

void particle_colors(const Snapshot& s, std::string_view mode, std::vector<uint32_t>& out, Legend& legend) {
  const ScalarField* field = s.scalar(mode);
  legend.scalar = field != nullptr;
  if (field == nullptr) {
    out.assign(s.composition_rgba.begin(), s.composition_rgba.end());
    return;
  }
  legend.range = field->range;
  legend.unit = field->unit;
  const Range range = field->range;
  const std::vector<float>& v = field->values;
  out.resize(v.size());
  // A uniform field (all at ambient temperature) sits mid-ramp, not at an end.
  const float span = range.hi - range.lo;
  const bool flat = !(span > 1e-6f * std::max(std::abs(range.hi), 1.0f));
  // The ramp sampled once, not per particle.
  std::array<uint32_t, 256> lut{};
  for (std::size_t k = 0; k < lut.size(); ++k) lut[k] = pack(ramp(static_cast<float>(k) / 255.0f));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const float t = flat ? 0.5f : (v[i] - range.lo) / span;
    const float c = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f);
    out[i] = lut[static_cast<std::size_t>(std::lround(c * 255.0f))];
  }
}

}  // namespace wisp::viewer
