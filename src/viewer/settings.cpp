#include "viewer/settings.h"

#include "wisp/scene_load.h"

namespace wisp::viewer {

Expected<SceneDef> validate_settings(const SceneDef& edited) {
  return parse_scene(scene_to_json(edited), "edited settings");
}

bool structural_change(const SceneDef& running, const SceneDef& edited) {
  const SolverDef &a = running.solver, &b = edited.solver;
  return a.particle_spacing != b.particle_spacing || a.smoothing_ratio != b.smoothing_ratio ||
         running.domain.min != edited.domain.min || running.domain.max != edited.domain.max ||
         running.domain.boundary != edited.domain.boundary ||
         running.compositions.size() != edited.compositions.size() ||
         running.emitters.size() != edited.emitters.size() || running.colliders.size() != edited.colliders.size();
}

std::string edited_scene_path(const SceneDef& scene) { return slug(scene.name) + "_edited.json"; }

}  // namespace wisp::viewer
