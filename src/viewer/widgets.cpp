#include "viewer/widgets.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace wisp::viewer::widgets {
namespace {

// A drag moves a value by about a percent of itself per pixel, so that
// both 1e-5 and 1e4 can be reached by hand.
float drag_speed(float v, float lo, float hi) {
  const float span = std::isfinite(hi - lo) ? hi - lo : 1e6f;
  return std::max(std::abs(v) * 0.01f, std::max(span * 1e-5f, 1e-6f));
}

constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp;

}  // namespace

bool edit(const char* label, float& v, float lo, float hi, const char* format, bool logarithmic) {
  const ImGuiSliderFlags flags = kClamp | (logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  const bool changed = ImGui::DragFloat(label, &v, drag_speed(v, lo, hi), lo, hi, format, flags);
  if (!std::isfinite(v)) v = std::clamp(0.0f, lo, hi);
  return changed;
}

bool edit(const char* label, double& v, double lo, double hi, const char* format) {
  const double speed = std::max(std::abs(v) * 0.01, 1e-4);
  return ImGui::DragScalar(label, ImGuiDataType_Double, &v, static_cast<float>(speed), &lo, &hi, format, kClamp);
}

bool edit(const char* label, int& v, int lo, int hi) { return ImGui::DragInt(label, &v, 1.0f, lo, hi, "%d", kClamp); }

bool edit(const char* label, uint32_t& v) { return ImGui::InputScalar(label, ImGuiDataType_U32, &v); }

bool edit(const char* label, uint64_t& v) { return ImGui::InputScalar(label, ImGuiDataType_U64, &v); }

bool edit(const char* label, bool& v) { return ImGui::Checkbox(label, &v); }

bool edit(const char* label, Vec3& v, float lo, float hi, const char* format) {
  float a[3] = {v.x, v.y, v.z};
  const float speed = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z), 0.1f}) * 0.005f;
  const bool changed = ImGui::DragFloat3(label, a, speed, lo, hi, format, kClamp);
  if (changed) v = Vec3{a[0], a[1], a[2]};
  return changed;
}

bool edit(const char* label, std::string& v) { return ImGui::InputText(label, &v); }

bool edit_color(const char* label, Vec3& rgb) {
  float a[3] = {rgb.x, rgb.y, rgb.z};
  const bool changed = ImGui::ColorEdit3(label, a, ImGuiColorEditFlags_Float);
  if (changed) rgb = Vec3{std::clamp(a[0], 0.0f, 1.0f), std::clamp(a[1], 0.0f, 1.0f), std::clamp(a[2], 0.0f, 1.0f)};
  return changed;
}

bool choose(const char* label, int& index, std::span<const std::string_view> names) {
  bool changed = false;
  const std::string current = index >= 0 && static_cast<std::size_t>(index) < names.size()
                                  ? std::string(names[static_cast<std::size_t>(index)])
                                  : std::string("?");
  if (ImGui::BeginCombo(label, current.c_str())) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::string name(names[k]);
      const bool selected = static_cast<int>(k) == index;
      if (ImGui::Selectable(name.c_str(), selected)) {
        changed = !selected;
        index = static_cast<int>(k);
      }
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  return changed;
}

void applies_on_reset() {
  ImGui::SameLine();
  ImGui::TextDisabled("(R)");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("applies on reset: it changes what the particles are");
}

void show(const char* label, const std::string& value) {
  ImGui::TextDisabled("%s", label);
  ImGui::SameLine();
  ImGui::TextUnformatted(value.c_str());
}

}  // namespace wisp::viewer::widgets
