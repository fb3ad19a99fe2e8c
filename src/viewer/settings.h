#pragma once
// Settings edited in the panel: checked the way a scene file is, and sorted
// into those a running world can take and those that need a new one.

#include <string>

#include "wisp/error.h"
#include "wisp/scene.h"

namespace wisp::viewer {

// The edited scene as the loader would read it back (scene_to_json, then
// parse_scene): the same validation, ranges and resolved defaults a scene
// file gets, so a value the panel lets through can also be saved and run.
Expected<SceneDef> validate_settings(const SceneDef& edited);

// Whether going from `running` to `edited` changes what the particles and
// the grid are: the spacing, the smoothing ratio, the domain's bounds and
// boundary, or how many compositions, emitters and colliders there are.
// Those apply only when the world is rebuilt.
bool structural_change(const SceneDef& running, const SceneDef& edited);

// The default name to save edited settings under: "<scene name>_edited.json".
std::string edited_scene_path(const SceneDef& scene);

}  // namespace wisp::viewer
