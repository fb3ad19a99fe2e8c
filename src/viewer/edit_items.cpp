// The scene's lists: compositions, emitters and the colliders' materials.
// Their number, and a composition's name (which names its attributes),
// stay as loaded.
#include <imgui.h>

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "viewer/edit_params.h"
#include "viewer/scene_editor.h"
#include "viewer/widgets.h"

namespace wisp::viewer {
namespace {

using widgets::edit;

bool edit_composition(CompositionDef& c) {
  return edit_params(params::composition_table(), &c, [&](const params::Param& p, bool& changed) {
    if (p.key == "species") {
      // The gas as the scene gave it: a molar mass, or species fractions.
      if (c.molar_mass > 0) {
        changed |= edit_param(params::row<&CompositionDef::molar_mass>(params::composition_table()), &c);
      } else if (ImGui::TreeNode("species (mass fractions, sum 1)")) {
        for (SpeciesFraction& f : c.species) changed |= edit(f.species.c_str(), f.mass_fraction, 0.0f, 1.0f, "%.4f");
        ImGui::TreePop();
      }
      return true;
    }
    return false;
  });
}

bool edit_shape(ShapeDef& s) {
  bool changed = false;
  const std::span<const params::ShapeKind> kinds = params::emitter_shapes();
  std::vector<std::string_view> names;  // panel drawing, not the step
  names.reserve(kinds.size());
  for (const auto& k : kinds) names.push_back(k.name);
  const params::ShapeKind* kind = params::find_shape(kinds, s.type);
  int index = kind ? static_cast<int>(kind - kinds.data()) : 0;
  if (kind && widgets::choose("shape", index, names)) {
    kind = &kinds[static_cast<std::size_t>(index)];
    s.type = kind->type;
    changed = true;
  }
  if (!kind) return changed;
  changed |= edit_params(*kind->keys, &s, [&](const params::Param& p, bool& row_changed) {
    if (!params::is<&ShapeDef::normal>(p)) return false;
    // A disc's normal stays a unit vector, as the loader makes it.
    if (edit("normal", s.normal, -1.0f, 1.0f)) {
      const Vec3 n = normalized(s.normal);
      s.normal = length(n) > 0 ? n : Vec3{0, 1, 0};
      row_changed = true;
    }
    return true;
  });
  return changed;
}

bool edit_emitter(EmitterDef& e, const std::vector<CompositionDef>& compositions) {
  return edit_params(params::emitter_table(), &e, [&](const params::Param& p, bool& changed) {
    if (p.key == "composition") {
      std::vector<std::string_view> names;  // panel drawing, not the step
      names.reserve(compositions.size());
      for (const auto& c : compositions) names.emplace_back(c.name);
      changed |= widgets::choose("composition", e.composition, names);
      return true;
    }
    if (p.key == "shape") {
      changed |= edit_shape(e.shape);
      return true;
    }
    if (params::is<&EmitterDef::stop>(p)) {
      if (e.mode != EmitMode::continuous) return true;
      bool forever = std::isinf(e.stop);
      if (edit("never stops", forever)) {
        e.stop = forever ? std::numeric_limits<double>::infinity() : e.start + 1.0;
        changed = true;
      }
      if (!forever) changed |= edit("stop (s)", e.stop, e.start, 1e6);
      return true;
    }
    // Emission rate: continuous mode only.
    return params::is<&EmitterDef::rate>(p) && e.mode != EmitMode::continuous;
  });
}

bool edit_material(MaterialDef& m) {
  widgets::show("preset", m.name.empty() ? std::string("(none)") : m.name);
  return edit_params(params::material_table(), &m);
}

}  // namespace

bool edit_compositions(std::vector<CompositionDef>& compositions) {
  bool changed = false;
  if (!ImGui::CollapsingHeader("Compositions")) return false;
  for (std::size_t k = 0; k < compositions.size(); ++k) {
    ImGui::PushID(static_cast<int>(k));
    if (ImGui::TreeNode("composition", "%s", compositions[k].name.c_str())) {
      changed |= edit_composition(compositions[k]);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  return changed;
}

bool edit_emitters(std::vector<EmitterDef>& emitters, const std::vector<CompositionDef>& compositions) {
  bool changed = false;
  if (!ImGui::CollapsingHeader("Emitters")) return false;
  for (std::size_t k = 0; k < emitters.size(); ++k) {
    ImGui::PushID(static_cast<int>(k));
    if (ImGui::TreeNode("emitter", "emitter %zu", k)) {
      changed |= edit_emitter(emitters[k], compositions);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  return changed;
}

bool edit_materials(std::vector<ColliderDef>& colliders) {
  bool changed = false;
  if (!ImGui::CollapsingHeader("Collider materials")) return false;
  for (std::size_t k = 0; k < colliders.size(); ++k) {
    ImGui::PushID(static_cast<int>(k));
    if (ImGui::TreeNode("collider", "collider %zu (%s)", k,
                        colliders[k].role == ColliderRole::container ? "container" : "obstacle")) {
      changed |= edit_material(colliders[k].material);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  return changed;
}

}  // namespace wisp::viewer
