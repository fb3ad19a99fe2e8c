// The scene's lists: compositions, emitters and the colliders' materials.
// Their number, and a composition's name (which names its attributes),
// stay as loaded.
#include <imgui.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>


#include "viewer/scene_editor.h"
#include "viewer/widgets.h"

namespace wisp::viewer {
namespace {

using widgets::edit;

bool edit_aerosol(AerosolDef& a) {
  bool changed = false;
  if (!ImGui::TreeNode("aerosol")) return false;
  changed |= edit("loading (kg/kg)", a.loading, 0.0f, 10.0f, "%.4g");
  changed |= edit("diameter (m)", a.diameter, 1e-9f, 1e-2f, "%.3g", true);
  changed |= edit("density (kg/m^3)", a.density, 1.0f, 30000.0f, "%.5g", true);
  changed |= edit("evaporation rate (1/s)", a.evaporation_rate, 0.0f, 1000.0f);
  changed |= edit("evaporates to", a.evaporates_to);
  ImGui::TreePop();
  return changed;
}

bool edit_composition(CompositionDef& c) {
  bool changed = false;
  if (c.molar_mass > 0) {
    changed |= edit("molar mass (kg/mol)", c.molar_mass, 0.002f, 1.0f, "%.5g");
  } else if (ImGui::TreeNode("species (mass fractions, sum 1)")) {
    for (SpeciesFraction& f : c.species) changed |= edit(f.species.c_str(), f.mass_fraction, 0.0f, 1.0f, "%.4f");
    ImGui::TreePop();
  }
  changed |= edit("temperature (K)", c.temperature, 1.0f, 5000.0f);
  changed |= edit("cooling rate (1/s)", c.cooling_rate, 0.0f, 100.0f);
  changed |= edit("thermal diffusivity (m^2/s)", c.thermal_diffusivity, 0.0f, 1.0f, "%.4g");
  changed |= edit("entrainment", c.entrainment, 0.0f, 1.0f);
  changed |= edit_aerosol(c.aerosol);
  changed |= widgets::edit_color("color", c.color);
  changed |= edit("albedo", c.albedo, 0.0f, 1.0f);
  changed |= edit("extinction (m^2/kg)", c.extinction, 0.0f, 1e6f, "%.5g");
  changed |= edit("lifetime (s)", c.lifetime, 1e-3f, 1e5f, "%.4g", true);
  changed |= edit("fade in (s)", c.fade_in, 0.0f, 1e4f);
  changed |= edit("fade out (s)", c.fade_out, 0.0f, 1e4f);
  return changed;
}

bool edit_shape(ShapeDef& s) {
  bool changed = false;
  // Emitters take these four.
  constexpr std::array<std::string_view, 4> names = {"point", "sphere", "disc", "box"};
  int type = static_cast<int>(s.type);
  if (type < static_cast<int>(names.size()) && widgets::choose("shape", type, names)) {
    s.type = static_cast<ShapeType>(type);
    changed = true;
  }
  changed |= edit("center (m)", s.center, -1e4f, 1e4f);
  if (s.type == ShapeType::sphere || s.type == ShapeType::disc) {
    changed |= edit("radius (m)", s.radius, 1e-4f, 1e4f, "%.4g", true);
  }
  if (s.type == ShapeType::disc) {
    if (edit("normal", s.normal, -1.0f, 1.0f)) {
      const Vec3 n = normalized(s.normal);
      s.normal = length(n) > 0 ? n : Vec3{0, 1, 0};
      changed = true;
    }
  }
  if (s.type == ShapeType::box) changed |= edit("size (m)", s.size, 1e-4f, 1e4f);
  return changed;
}

bool edit_emitter(EmitterDef& e, const std::vector<CompositionDef>& compositions) {
  bool changed = false;
  std::vector<std::string_view> names;  // panel drawing, not the step
  names.reserve(compositions.size());
  for (const auto& c : compositions) names.emplace_back(c.name);
  changed |= widgets::choose("composition", e.composition, names);
  constexpr std::array<std::string_view, 2> modes = {"continuous", "burst"};
  int mode = static_cast<int>(e.mode);
  if (widgets::choose("mode", mode, modes)) {
    e.mode = static_cast<EmitMode>(mode);
    changed = true;
  }
  changed |= edit_shape(e.shape);
  if (e.mode == EmitMode::continuous) changed |= edit("rate (1/s)", e.rate, 0.0f, 1e9f, "%.5g", true);
  changed |= edit("velocity (m/s)", e.velocity, -1000.0f, 1000.0f);
  changed |= edit("velocity jitter (m/s)", e.velocity_jitter, 0.0f, 100.0f);
  changed |= edit("position jitter (spacings)", e.position_jitter, 0.0f, 10.0f);
  changed |= edit("temperature (K)", e.temperature, 1.0f, 5000.0f);
  changed |= edit("lifetime (s)", e.lifetime, 1e-3f, 1e5f, "%.4g", true);
  changed |= edit("start (s)", e.start, 0.0, 1e6);
  if (e.mode == EmitMode::continuous) {
    bool forever = std::isinf(e.stop);
    if (edit("never stops", forever)) {
      e.stop = forever ? std::numeric_limits<double>::infinity() : e.start + 1.0;
      changed = true;
    }
    if (!forever) changed |= edit("stop (s)", e.stop, e.start, 1e6);
  }
  changed |= edit("seed", e.seed);
  return changed;
}

bool edit_material(MaterialDef& m) {
  bool changed = false;
  widgets::show("preset", m.name.empty() ? std::string("(none)") : m.name);
  changed |= edit("friction", m.friction, 0.0f, 10.0f);
  changed |= edit("roughness", m.roughness, 0.0f, 1.0f);
  changed |= edit("restitution", m.restitution, 0.0f, 1.0f);
  changed |= edit("temperature (K)", m.temperature, 1.0f, 5000.0f);
  changed |= edit("heat transfer (W/m^2K)", m.heat_transfer, 0.0f, 1e5f, "%.4g");
  changed |= edit("deposition", m.deposition, 0.0f, 1.0f);
  changed |= edit("porosity", m.porosity, 0.0f, 1.0f);
  changed |= edit("pressure loss", m.pressure_loss, 0.0f, 1.0f);
  changed |= edit("filtering", m.filtering, 0.0f, 1.0f);
  return changed;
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
