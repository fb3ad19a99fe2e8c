#pragma once
// Built-in presets: named compositions and collider materials, each value with
// where it comes from. Scenes refer to them by name ("preset", "material");
// `wisp presets` lists them. Later issues add physically grounded smoke types.

#include <string>
#include <vector>

#include "wisp/scene.h"

namespace wisp {

struct PresetValue {
  std::string key;
  std::string value;   // as it would be written in a scene
  std::string source;  // where the value comes from
};

struct CompositionPreset {
  std::string name;
  std::string description;
  CompositionDef def;
  std::vector<PresetValue> values;
};

struct MaterialPreset {
  std::string name;
  std::string description;
  MaterialDef material;
  std::vector<PresetValue> values;
};

const std::vector<CompositionPreset>& composition_presets();
const std::vector<MaterialPreset>& material_presets();
const CompositionPreset* find_composition_preset(std::string_view name);
const MaterialPreset* find_material_preset(std::string_view name);

}  // namespace wisp
