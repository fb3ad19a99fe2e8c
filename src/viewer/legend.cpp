#include "viewer/legend.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace wisp::viewer {
namespace {

ImU32 to_imgui(Vec3 c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, 1.0f)); }

}  // namespace

void draw_legend(const Legend& legend) {
  if (!legend.scalar) return;
  const Range range = legend.range;
  // A fraction's unit, 1, would read as a digit after the number.
  const std::string unit = legend.unit == "1" ? std::string() : legend.unit;
  const float width = ImGui::GetContentRegionAvail().x, height = 14.0f;
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  // The ramp is piecewise linear between its stops: one gradient per piece.
  constexpr int pieces = 4;
  for (int k = 0; k < pieces; ++k) {
    const float t0 = static_cast<float>(k) / pieces, t1 = static_cast<float>(k + 1) / pieces;
    const ImU32 c0 = to_imgui(ramp(t0)), c1 = to_imgui(ramp(t1));
    draw->AddRectFilledMultiColor(ImVec2(at.x + width * t0, at.y), ImVec2(at.x + width * t1, at.y + height), c0, c1, c1,
                                  c0);
  }
  ImGui::Dummy(ImVec2(width, height));
  ImGui::Text("%.4g %s", static_cast<double>(range.lo), unit.c_str());
  char label[64];
  std::snprintf(label, sizeof(label), "%.4g %s", static_cast<double>(range.hi), unit.c_str());
  ImGui::SameLine(std::max(width - ImGui::CalcTextSize(label).x, 0.0f) + ImGui::GetStyle().WindowPadding.x);
  ImGui::TextUnformatted(label);
}

}  // namespace wisp::viewer
