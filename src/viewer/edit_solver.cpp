// The solver, the ambient air and the domain.
#include <imgui.h>

#include <array>
#include <string_view>

#include "viewer/scene_editor.h"
#include "viewer/widgets.h"

namespace wisp::viewer {

using widgets::edit;

bool edit_solver(SolverDef& s) {
  bool changed = false;
  if (!ImGui::CollapsingHeader("Solver")) return false;
  ImGui::PushID("solver");
  changed |= edit("particle spacing (m)", s.particle_spacing, 1e-4f, 1.0f, "%.4g", true);
  widgets::applies_on_reset();
  changed |= edit("smoothing ratio", s.smoothing_ratio, 0.5f, 4.0f);
  widgets::applies_on_reset();
  changed |= edit("rest density (kg/m^3)", s.rest_density, 1e-3f, 1e3f, "%.4g", true);
  changed |= edit("stiffness (m^2/s^2)", s.stiffness, 1e-2f, 1e5f, "%.4g", true);
  changed |= edit("clamp pressure", s.clamp_pressure);
  changed |= edit("viscosity (m^2/s)", s.viscosity, 0.0f, 10.0f, "%.4g");
  changed |= edit("thermal diffusivity (m^2/s)", s.thermal_diffusivity, 0.0f, 1.0f, "%.4g");
  changed |= edit("cooling rate (1/s)", s.cooling_rate, 0.0f, 100.0f);
  changed |= edit("mixing diffusivity (m^2/s)", s.mixing_diffusivity, 0.0f, 1.0f, "%.4g");
  changed |= edit("drag (1/s)", s.drag, 0.0f, 100.0f);
  changed |= edit("vorticity confinement (1/s)", s.vorticity_confinement, 0.0f, 100.0f);
  changed |= edit("damping", s.damping, 0.0f, 100.0f);
  changed |= edit("buoyancy scale", s.buoyancy_scale, -100.0f, 100.0f);
  changed |= edit("max speed (m/s)", s.max_speed, 1e-2f, 1e5f, "%.4g", true);
  changed |= edit("max particles", s.max_particles);
  if (s.max_particles == 0) s.max_particles = 1;

  constexpr std::array<std::string_view, 2> neighbour_names = {"exact", "cell_average"};
  int neighbours = static_cast<int>(s.neighbours);
  if (widgets::choose("neighbours", neighbours, neighbour_names)) {
    s.neighbours = static_cast<NeighbourMode>(neighbours);
    changed = true;
  }
  constexpr std::array<std::string_view, 2> solver_names = {"wcsph", "dfsph"};
  int solver = static_cast<int>(s.pressure_solver);
  if (widgets::choose("pressure solver", solver, solver_names)) {
    s.pressure_solver = static_cast<PressureSolver>(solver);
    changed = true;
  }

  if (ImGui::TreeNode("time step")) {
    changed |= edit("adaptive", s.time_step.adaptive);
    if (s.time_step.adaptive) {
      changed |= edit("max (s)", s.time_step.max, 1e-6f, 1.0f, "%.4g", true);
      changed |= edit("CFL number", s.time_step.cfl, 0.01f, 1.0f);
    } else {
      changed |= edit("fixed (s)", s.time_step.fixed, 1e-6f, 1.0f, "%.4g", true);
    }
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("turbulence")) {
    changed |= edit("amplitude (m/s^2)", s.turbulence.amplitude, 0.0f, 1000.0f);
    changed |= edit("scale (m)", s.turbulence.scale, 1e-4f, 100.0f, "%.4g", true);
    changed |= edit("frequency (1/s)", s.turbulence.frequency, 0.0f, 1000.0f);
    changed |= edit("seed", s.turbulence.seed);
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("dfsph")) {
    changed |= edit("max density error", s.dfsph.max_density_error, 1e-6f, 0.5f, "%.4g", true);
    changed |= edit("max divergence error", s.dfsph.max_divergence_error, 1e-6f, 0.5f, "%.4g", true);
    changed |= edit("max iterations", s.dfsph.max_iterations, 1, 10000);
    ImGui::TreePop();
  }
  ImGui::PopID();
  return changed;
}

bool edit_environment(AmbientDef& a, DomainDef& d) {
  bool changed = false;
  if (ImGui::CollapsingHeader("Ambient")) {
    ImGui::PushID("ambient");
    changed |= edit("temperature (K)", a.temperature, 1.0f, 5000.0f);
    changed |= edit("pressure (Pa)", a.pressure, 1000.0f, 1e7f, "%.6g", true);
    changed |= edit("gravity (m/s^2)", a.gravity, -1000.0f, 1000.0f);
    changed |= edit("wind (m/s)", a.wind, -1000.0f, 1000.0f);
    ImGui::PopID();
  }
  if (ImGui::CollapsingHeader("Domain")) {
    ImGui::PushID("domain");
    changed |= edit("min (m)", d.min, -1e4f, 1e4f);
    widgets::applies_on_reset();
    changed |= edit("max (m)", d.max, -1e4f, 1e4f);
    widgets::applies_on_reset();
    constexpr std::array<std::string_view, 2> boundary_names = {"open", "closed"};
    int boundary = static_cast<int>(d.boundary);
    if (widgets::choose("boundary", boundary, boundary_names)) {
      d.boundary = static_cast<Boundary>(boundary);
      changed = true;
    }
    widgets::applies_on_reset();
    changed |= edit("wall friction", d.friction, 0.0f, 10.0f);
    changed |= edit("wall restitution", d.restitution, 0.0f, 1.0f);
    ImGui::PopID();
  }
  return changed;
}

}  // namespace wisp::viewer
