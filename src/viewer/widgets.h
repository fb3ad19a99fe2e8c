#pragma once
// The panel's editing widgets, one per kind of value. Each clamps to a range
// that makes physical sense, so a drag cannot produce a value the scene
// loader would refuse, and returns true when the value changed.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "wisp/vec3.h"

namespace wisp::viewer::widgets {

bool edit(const char* label, float& v, float lo, float hi, const char* format = "%.4g", bool logarithmic = false);
bool edit(const char* label, double& v, double lo, double hi, const char* format = "%.4g");
bool edit(const char* label, int& v, int lo, int hi);
bool edit(const char* label, uint32_t& v);
bool edit(const char* label, uint64_t& v);
bool edit(const char* label, bool& v);
bool edit(const char* label, Vec3& v, float lo, float hi, const char* format = "%.3f");
bool edit(const char* label, std::string& v);
bool edit_color(const char* label, Vec3& rgb);
// A choice among `names`; `index` is the chosen one's position.
bool choose(const char* label, int& index, std::span<const std::string_view> names);

// Marks the widget just drawn as one whose edits wait for a reset.
void applies_on_reset();
// A label and a value that cannot be edited.
void show(const char* label, const std::string& value);

}  // namespace wisp::viewer::widgets
