#include "wisp/compiled_scene.h"

#include <utility>

#include "colliders/solid.h"

namespace wisp {

CompiledScene::CompiledScene(SceneDef def, std::vector<Solid> solids)
    : def_(std::move(def)), solids_(std::make_shared<const std::vector<Solid>>(std::move(solids))) {}
CompiledScene::~CompiledScene() = default;
CompiledScene::CompiledScene(const CompiledScene&) = default;
CompiledScene& CompiledScene::operator=(const CompiledScene&) = default;

std::size_t CompiledScene::collider_count() const { return solids_->size(); }
const Solid& CompiledScene::solid(std::size_t c) const { return solids_->at(c); }

std::shared_ptr<const CompiledScene> CompiledScene::with_output(const OutputDef& output) const {
  auto out = std::make_shared<CompiledScene>(*this);
  out->def_.output = output;
  return out;
}

}  // namespace wisp
