// wisp validate SCENE: checks a scene and estimates what it will cost.
#include <cstdio>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "wisp/gas.h"
#include "wisp/settling.h"
#include "wisp/estimate.h"
#include "wisp/scene_load.h"

namespace wisp::cli {
namespace {

std::string bytes_text(double b) {
  if (b >= 1e9) return fmt::format("{:.2f} GB", b / 1e9);
  if (b >= 1e6) return fmt::format("{:.1f} MB", b / 1e6);
  return fmt::format("{:.0f} kB", b / 1e3);
}

int validate(const std::string& path, int ranks) {
  auto compiled = load_compiled_scene(path);
  if (!compiled) return report(compiled.error());
  const SceneDef* scene = &(*compiled)->def();
  const SceneEstimate e = estimate(*scene);
  const SolverDef& s = scene->solver;
  std::printf("%s: valid scene \"%s\"\n", path.c_str(), scene->name.c_str());
  bool entrains = false;
  for (const CompositionDef& c : scene->compositions) entrains = entrains || c.entrainment > 0;
  std::printf("  particles at peak: %zu (at t = %.2f s; an upper bound where borders are open%s)\n", e.peak_particles,
              e.peak_time, entrains ? ", not counting those that entrained air makes" : "");
  std::printf("  memory estimate:   %s\n", bytes_text(static_cast<double>(e.memory_bytes)).c_str());
  if (ranks > 1) {
    const SpreadEstimate r = spread_estimate(*scene, e, ranks);
    std::printf("  spread over %d processes (mpirun -np %d): %zu particles and about %zu ghosts each, %s each; "
                "the first %s (it joins the pictures)\n",
                ranks, ranks, r.particles_per_rank, r.ghosts_per_rank,
                bytes_text(static_cast<double>(r.memory_per_rank)).c_str(),
                bytes_text(static_cast<double>(r.memory_first_rank)).c_str());
  }
  if (s.time_step.adaptive) {
    std::printf("  time step:         %.3g ms (adaptive, at most %.3g ms, CFL %.2g), at least %s steps for %.2f s\n",
                e.dt * 1e3, s.time_step.max * 1e3, s.time_step.cfl, steps_text(e.steps).c_str(), e.duration);
  } else {
    std::printf("  time step:         %.3g ms (fixed), %s steps for %.2f s\n", e.dt * 1e3, steps_text(e.steps).c_str(),
                e.duration);
  }
  std::printf("  kernel:            h = %.4g m, support %.4g m, air particle mass %.3g kg, sound speed %.3g m/s\n",
              s.h(), s.support(), s.particle_mass(), std::sqrt(static_cast<double>(s.stiffness)));
  for (const CompositionDef& c : scene->compositions) {
    // What the composition's gas weighs at its source, and what that makes it do.
    double inv_m = 0;
    for (const auto& f : c.species) {
      const GasSpecies* g = find_gas_species(f.species);
      inv_m += f.mass_fraction / (g ? g->molar_mass : static_cast<double>(c.molar_mass));
    }
    const double pa = scene->ambient.pressure, ta = scene->ambient.temperature;
    const double rho_p = ideal_gas_density(pa, 1.0 / inv_m, c.temperature, c.aerosol.loading);
    const double rho_a = ideal_gas_density(pa, kMolarMassAir, ta, 0.0);
    const double g = length(scene->ambient.gravity);
    // The aerosol settles through the composition's own gas at its source.
    const AirProperties air = air_at(c.temperature, pa);
    std::printf("  composition %s: %.4g kg/m^3 at %.5g K (air %.4g), buoyancy %+.3g m/s^2 up, settling %.3g m/s\n",
                c.name.c_str(), rho_p, static_cast<double>(c.temperature), rho_a, -g * (1 - rho_a / rho_p),
                c.aerosol.loading > 0 || c.aerosol.evaporation_rate > 0
                    ? settling_speed(c.aerosol.diameter, c.aerosol.density, g, air)
                    : 0.0);
  }
  std::printf("  output:            %d frames at %g fps, up to %s of frame files\n", scene->output.frames + 1,
              scene->output.fps, bytes_text(static_cast<double>(e.output_bytes)).c_str());
  for (const auto& w : e.warnings) std::fprintf(stderr, "wisp: warning: %s: %s\n", path.c_str(), w.c_str());
  // Valid, but wisp run refuses it: said here, where the user checks first.
  if (const std::string m = too_many_steps(*scene, e); !m.empty()) {
    std::fprintf(stderr, "wisp: warning: %s: %s\n", path.c_str(), m.c_str());
  }
  return exit_ok;
}

}  // namespace

void add_validate(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  auto ranks = std::make_shared<int>(1);
  CLI::App* cmd = app.add_subcommand("validate", "Check a scene file and estimate its cost; runs nothing");
  cmd->add_option("scene", *path, "Scene file (JSON)")->required();
  cmd->add_option("--ranks", *ranks, "Also estimate each process's share of a run spread over N (mpirun -np N)")
      ->check(CLI::Range(1, 1000000));
  cmd->callback([path, ranks, &exit_code] { exit_code = validate(*path, *ranks); });
}

}  // namespace wisp::cli
