#pragma once
// Reading the "colliders" section: shapes (analytic, meshes, combinations),
// materials and motion (scene-format.md, "colliders").

#include <string_view>
#include <vector>

#include "scene/json_reader.h"
#include "wisp/scene.h"

namespace wisp {

// `origin` is the scene's path (or "<string>"): mesh files are found relative
// to its folder. Needs the solver (spacing) and ambient (wall temperature)
// already read.
std::vector<ColliderDef> read_colliders(ObjectReader& root, const SolverDef& solver, const AmbientDef& ambient,
                                        std::string_view origin);
// Reads a rotation object: {"axis": [x, y, z], "angle": degrees},
// {"euler": [x, y, z]} (degrees) or {"quaternion": [w, x, y, z]}.
Quat read_rotation(const Json& j, const std::string& pointer);

}  // namespace wisp
