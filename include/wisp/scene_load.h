#pragma once
// Reading and writing scene files (JSON). Every value is validated here, once:
// unknown keys (with a "did you mean"), wrong types, out-of-range and
// non-finite values are errors that name the JSON pointer; a syntax error
// names the line and column. docs/scene-format.md documents the format.
// Loading is two steps: the definitions (no file but the scene is read), then
// compiling them, which builds the colliders' solids and reads their meshes.

#include <memory>
#include <string>
#include <string_view>

#include "wisp/compiled_scene.h"
#include "wisp/error.h"
#include "wisp/scene.h"

namespace wisp {

// Reads and validates a scene file, then builds its colliders: what a
// command that runs or draws the scene loads.
Expected<std::shared_ptr<const CompiledScene>> load_compiled_scene(const std::string& path);
// Builds every collider's solid, reading its mesh files; a mesh that cannot
// be read or built is an error at "origin: /colliders/k/shape", as in a file.
Expected<std::shared_ptr<const CompiledScene>> compile_scene(SceneDef scene, std::string_view origin = "<string>");

// The definitions alone (mesh files are not read). Error::where is "path" or
// "path:line:col" or "path: /json/pointer".
Expected<SceneDef> load_scene_file(const std::string& path);
// Validates scene text; `origin` names it in errors (a path, or "<string>").
Expected<SceneDef> parse_scene(std::string_view text, std::string_view origin = "<string>");
// The scene as JSON with every default filled in (scene.resolved.json);
// parse_scene() of it gives the same scene back.
std::string scene_to_json(const SceneDef& scene);
// The scene with the value at `pointer` ("/solver/viscosity") replaced by
// `value_json` (JSON text), validated as a scene file holding it would be: a
// value out of range, of the wrong type, or under an unknown key fails with
// the error that file would give, where "origin: /json/pointer". For
// programs that set parameters by key (the Python module).
Expected<SceneDef> with_scene_value(const SceneDef& scene, std::string_view pointer, std::string_view value_json,
                                    std::string_view origin = "<string>");
// A name fit for a folder: lower case, letters, digits, '-' and '_'.
std::string slug(std::string_view name);

}  // namespace wisp
