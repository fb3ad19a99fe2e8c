// The solver, the ambient air and the domain: their tables' rows
// (src/scene/params_solver.cpp), with the time step's two forms beside them.
#include <imgui.h>

#include "viewer/edit_params.h"
#include "viewer/scene_editor.h"
#include "viewer/widgets.h"

namespace wisp::viewer {

bool edit_solver(SolverDef& s) {
  if (!ImGui::CollapsingHeader("Solver")) return false;
  ImGui::PushID("solver");
  const bool changed = edit_params(params::solver_table(), &s, [&](const params::Param& p, bool& edited) {
    if (p.sub != &params::time_step_table()) return false;
    if (ImGui::TreeNode("time step")) {
      TimeStepDef& t = s.time_step;
      edited |= widgets::edit("adaptive", t.adaptive);
      // The rows of the form in use: {"max", "cfl"} or {"fixed"}.
      for (const params::Param& row : p.sub->params) {
        const bool fixed_row = params::is<&TimeStepDef::fixed>(row);
        if (fixed_row != !t.adaptive) continue;
        ImGui::PushID(row.key.data(), row.key.data() + row.key.size());
        edited |= edit_param(row, &t);
        ImGui::PopID();
      }
      ImGui::TreePop();
    }
    return true;
  });
  ImGui::PopID();
  return changed;
}

bool edit_environment(AmbientDef& a, DomainDef& d) {
  bool changed = false;
  if (ImGui::CollapsingHeader("Ambient")) {
    ImGui::PushID("ambient");
    changed |= edit_params(params::ambient_table(), &a);
    ImGui::PopID();
  }
  if (ImGui::CollapsingHeader("Domain")) {
    ImGui::PushID("domain");
    changed |= edit_params(params::domain_table(), &d);
    ImGui::PopID();
  }
  return changed;
}

}  // namespace wisp::viewer
