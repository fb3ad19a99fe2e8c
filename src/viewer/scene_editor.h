#pragma once
// The panel's sections of scene settings. Each draws its widgets for the
// values in place and returns true when one changed; values that change
// what the particles are carry an "applies on reset" mark.

#include <vector>

#include "wisp/scene.h"

namespace wisp::viewer {

bool edit_solver(SolverDef& s);
bool edit_environment(AmbientDef& a, DomainDef& d);
bool edit_compositions(std::vector<CompositionDef>& compositions);
bool edit_emitters(std::vector<EmitterDef>& emitters, const std::vector<CompositionDef>& compositions);
bool edit_materials(std::vector<ColliderDef>& colliders);

}  // namespace wisp::viewer
