#pragma once
// A scene ready to simulate and draw: its definitions and each collider's
// solid, built once (mesh files read, their distance fields computed) when
// the scene is loaded. Immutable, so the world, the pictures and the viewer
// share one (std::shared_ptr<const CompiledScene>) instead of each building
// the colliders again. The scene loader makes them (compile_scene,
// wisp/scene_load.h); nothing here reads a file.

#include <cstddef>
#include <memory>
#include <vector>

#include "wisp/scene.h"

namespace wisp {

class Solid;  // colliders/solid.h

class CompiledScene {
 public:
  // `solids` were built for def.colliders, one each, in order.
  CompiledScene(SceneDef def, std::vector<Solid> solids);
  ~CompiledScene();
  CompiledScene(const CompiledScene&);
  CompiledScene& operator=(const CompiledScene&);

  const SceneDef& def() const { return def_; }
  std::size_t collider_count() const;
  const Solid& solid(std::size_t c) const;
  // The same scene and solids with other output settings (frames, fps,
  // pictures), which no solid depends on: the solids are shared, not rebuilt.
  std::shared_ptr<const CompiledScene> with_output(const OutputDef& output) const;

 private:
  SceneDef def_;
  std::shared_ptr<const std::vector<Solid>> solids_;
};

}  // namespace wisp
