#include "viewer/edit_params.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "viewer/widgets.h"

namespace wisp::viewer {
namespace {

using params::Param;
using params::Type;

std::string label_of(const Param& p) {
  std::string s(p.key);
  std::replace(s.begin(), s.end(), '_', ' ');
  if (!p.unit.empty() && p.unit != "1") s += " (" + std::string(p.unit) + ")";
  return s;
}

// The valid range as the closest values of T inside it.
template <class T>
T clamp_valid(T v, const params::Bounds& b) {
  const auto lo = static_cast<T>(b.has_lo() ? b.lo : -std::numeric_limits<T>::max());
  const auto hi = static_cast<T>(b.has_hi() ? b.hi : std::numeric_limits<T>::max());
  const T inf = std::numeric_limits<T>::infinity();
  const T low = b.lo_open ? std::nextafter(lo, inf) : lo;
  const T high = b.hi_open ? std::nextafter(hi, -inf) : hi;
  if (!std::isfinite(v)) v = 0;
  return std::clamp(v, low, high);
}

// The drag's range: the row's slider, else the valid range where it is finite.
void soft_range(const Param& p, float& lo, float& hi) {
  if (p.ui_lo != p.ui_hi) {
    lo = p.ui_lo;
    hi = p.ui_hi;
    return;
  }
  lo = p.valid.has_lo() ? static_cast<float>(p.valid.lo) : -1e4f;
  hi = p.valid.has_hi() ? static_cast<float>(p.valid.hi) : lo + 1e4f;
}

template <class T>
T clamp_whole(T v, const params::Bounds& b) {
  const double lo = b.has_lo() ? std::ceil(b.lo + (b.lo_open ? 0.5 : 0.0)) : 0.0;
  const double hi = b.has_hi() ? std::floor(b.hi - (b.hi_open ? 0.5 : 0.0)) : static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<T>(std::clamp(static_cast<double>(v), lo, hi));
}

}  // namespace

bool edit_param(const Param& p, void* owner) {
  if (!p.field || p.has(params::kNoPanel)) return false;
  const std::string label = label_of(p);
  void* f = p.field(owner);
  bool changed = false;
  float lo = 0, hi = 0;
  soft_range(p, lo, hi);
  switch (p.type) {
    case Type::f32: {
      auto& v = *static_cast<float*>(f);
      const float speed = std::max(std::abs(v) * 0.01f, std::max((hi - lo) * 1e-5f, 1e-6f));
      changed = ImGui::DragFloat(label.c_str(), &v, speed, lo, hi, "%.4g", p.ui_log ? ImGuiSliderFlags_Logarithmic : 0);
      v = clamp_valid(v, p.valid);
      break;
    }
    case Type::f64: {
      auto& v = *static_cast<double*>(f);
      const double dlo = lo, dhi = hi;
      changed = ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &v, static_cast<float>(std::max(std::abs(v) * 0.01, 1e-4)),
                                  &dlo, &dhi, "%.4g");
      v = clamp_valid(v, p.valid);
      break;
    }
    case Type::i32: {
      auto& v = *static_cast<int*>(f);
      changed = ImGui::DragInt(label.c_str(), &v, 1.0f, static_cast<int>(lo), static_cast<int>(hi));
      v = clamp_whole(v, p.valid);
      break;
    }
    case Type::u32: {
      auto& v = *static_cast<uint32_t*>(f);
      changed = ImGui::InputScalar(label.c_str(), ImGuiDataType_U32, &v);
      v = clamp_whole(v, p.valid);
      break;
    }
    case Type::u64: {
      auto& v = *static_cast<uint64_t*>(f);
      changed = ImGui::InputScalar(label.c_str(), ImGuiDataType_U64, &v);
      v = clamp_whole(v, p.valid);
      break;
    }
    case Type::boolean: changed = widgets::edit(label.c_str(), *static_cast<bool*>(f)); break;
    case Type::string: {
      auto& v = *static_cast<std::string*>(f);
      const std::vector<std::string> names = p.dynamic_names ? p.dynamic_names() : std::vector<std::string>(p.names.begin(), p.names.end());
      if (names.empty()) {
        changed = widgets::edit(label.c_str(), v);
        break;
      }
      std::vector<std::string_view> views(names.begin(), names.end());  // panel drawing, not the step
      int index = static_cast<int>(std::find(names.begin(), names.end(), v) - names.begin());
      if (widgets::choose(label.c_str(), index, views) && static_cast<std::size_t>(index) < names.size()) {
        v = names[static_cast<std::size_t>(index)];
        changed = true;
      }
      break;
    }
    case Type::choice: {
      int index = params::choice_index(p, owner);
      if (widgets::choose(label.c_str(), index, p.names)) {
        params::set_choice_index(p, owner, index);
        changed = true;
      }
      break;
    }
    case Type::vec3: {
      auto& v = *static_cast<Vec3*>(f);
      if (p.unit == "linear RGB") {
        changed = widgets::edit_color(label.c_str(), v);
      } else {
        float a[3] = {v.x, v.y, v.z};
        const float speed = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z), 0.1f}) * 0.005f;
        changed = ImGui::DragFloat3(label.c_str(), a, speed, lo, hi, "%.3f");
        if (changed) v = Vec3{a[0], a[1], a[2]};
      }
      v = Vec3{clamp_valid(v.x, p.valid), clamp_valid(v.y, p.valid), clamp_valid(v.z, p.valid)};
      break;
    }
    case Type::section:
      if (p.has(params::kInline)) return edit_params(*p.sub, f);
      if (ImGui::TreeNode(label.c_str())) {
        changed = edit_params(*p.sub, f);
        ImGui::TreePop();
      }
      return changed;
  }
  if (p.has(params::kOnReset)) widgets::applies_on_reset();
  return changed;
}

bool edit_params(const params::Table& t, void* owner, const RowHook& hook) {
  bool changed = false;
  for (const Param& p : t.params) {
    ImGui::PushID(p.key.data(), p.key.data() + p.key.size());
    bool drawn = false;
    if (hook && hook(p, drawn)) {
      changed |= drawn;
    } else if (!p.has(params::kCustom) || p.type == Type::section) {
      changed |= edit_param(p, owner);
    }
    ImGui::PopID();
  }
  return changed;
}

}  // namespace wisp::viewer
