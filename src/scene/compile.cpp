// SceneDef -> CompiledScene: every collider's solid built, its meshes read
// from their files. The last check of a scene, after every one that is cheap,
// and named like the loader's own errors (origin: /colliders/k/shape).
#include <fmt/format.h>

#include <utility>

#include "colliders/collider.h"
#include "scene/enclosure.h"
#include "wisp/compiled_scene.h"
#include "wisp/mesh.h"
#include "wisp/scene_load.h"

namespace wisp {

Expected<std::shared_ptr<const CompiledScene>> compile_scene(SceneDef scene, std::string_view origin) {
  std::vector<Solid> solids;
  solids.reserve(scene.colliders.size());
  for (std::size_t k = 0; k < scene.colliders.size(); ++k) {
    Expected<Solid> solid = Solid::build(scene.colliders[k].shape, "", exact_band(scene.solver), &load_mesh_file);
    if (!solid) {
      return Error{Error::Kind::invalid_input, fmt::format("{}: /colliders/{}/shape", origin, k), solid.error().text()};
    }
    solids.push_back(std::move(*solid));
  }
  auto compiled = std::make_shared<const CompiledScene>(std::move(scene), std::move(solids));
  if (Status e = check_emitters_reach_an_outflow(*compiled, origin)) return *e;
  return compiled;
}

Expected<std::shared_ptr<const CompiledScene>> load_compiled_scene(const std::string& path) {
  auto scene = load_scene_file(path);
  if (!scene) return scene.error();
  return compile_scene(std::move(*scene), path);
}

}  // namespace wisp
