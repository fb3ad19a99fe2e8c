#include "wisp/presets.h"

namespace wisp {

const std::vector<CompositionPreset>& composition_presets() {
  static const std::vector<CompositionPreset> presets = [] {
    std::vector<CompositionPreset> p;
    CompositionDef smoke;
    smoke.name = "smoke";
    smoke.color = {0.8f, 0.8f, 0.8f};
    p.push_back({"smoke", "generic grey smoke: air-like gas, buoyant by temperature alone", smoke,
                 {{"color", "[0.8, 0.8, 0.8]", "light grey, the original prototype's look"}}});
    CompositionDef soot = smoke;
    soot.name = "soot";
    soot.color = {0.15f, 0.14f, 0.13f};
    p.push_back({"soot", "dark smoke of a sooty flame", soot,
                 {{"color", "[0.15, 0.14, 0.13]", "near-black: soot albedo is low (about 0.2)"}}});
    return p;
  }();
  return presets;
}

const std::vector<MaterialPreset>& material_presets() {
  static const std::vector<MaterialPreset> presets = {
      {"smooth", "glass-like: smoke slides along it", 0.0f, 0.0f,
       {{"friction", "0", "slip wall"}, {"restitution", "0", "gas does not bounce"}}},
      {"default", "painted or plastic surface", 0.3f, 0.0f,
       {{"friction", "0.3", "partial slip"}, {"restitution", "0", "gas does not bounce"}}},
      {"rough", "rough concrete or brick: smoke is held back", 1.0f, 0.0f,
       {{"friction", "1.0", "near no-slip"}, {"restitution", "0", "gas does not bounce"}}},
  };
  return presets;
}

const CompositionPreset* find_composition_preset(std::string_view name) {
  for (const auto& p : composition_presets()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const MaterialPreset* find_material_preset(std::string_view name) {
  for (const auto& p : material_presets()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace wisp
