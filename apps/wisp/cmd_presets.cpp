// wisp presets: the built-in compositions and materials, with every value and its source.
#include <cstdio>
#include <string>

#include "commands.h"
#include "wisp/gas.h"
#include "wisp/presets.h"

namespace wisp::cli {
namespace {

void print_values(const std::vector<PresetValue>& values) {
  for (const auto& v : values) {
    std::printf("    %-25s %s\n", v.key.c_str(), v.value.c_str());
    std::printf("    %-25s   source: %s\n", "", v.source.c_str());
  }
}

int presets() {
  std::printf("Compositions (scene: \"compositions\": {\"NAME\": {\"preset\": \"...\"}}):\n");
  for (const auto& p : composition_presets()) {
    std::printf("  %s: %s\n", p.name.c_str(), p.description.c_str());
    print_values(p.values);
  }
  std::printf("\nGas species (a composition's \"species\": {\"NAME\": mass fraction, ...}):\n");
  for (const GasSpecies& g : gas_species()) {
    std::printf("  %-20s %.7g kg/mol  c_p %6.0f J/(kg K)   source: %s\n", std::string(g.name).c_str(),
                g.molar_mass, g.heat_capacity, std::string(g.source).c_str());
  }
  std::printf("  (c_p at 300 K: Incropera & DeWitt, Table A.4; water vapour the NIST WebBook's ideal gas; the\n"
              "   glycol vapours and a composition's own \"<name>_gas\" take air's)\n");
  std::printf("\nModels the values feed:\n"
              "  settling        Stokes-Cunningham with Schiller-Naumann drag at every Reynolds number, in the gas\n"
              "                  around the aerosol at its temperature T and the ambient pressure p: Sutherland's\n"
              "                  viscosity 1.458e-6 T^1.5 / (T + 110.4) Pa s, mean free path 66 nm (101325 / p)\n"
              "                  (T / 293.15) (1 + 110/293.15) / (1 + 110/T) (Hinds 1999, eqs. 2.25-2.28)\n"
              "  wall heat       m c_p dT/dt = h spacing^2 (T_wall - T): the particle's own mass and its\n"
              "                  composition's c_p (the species' by mass fraction)\n"
              "  rest density    solver.rest_density defaults to the ambient air's p M / (R T) (1.204 kg/m^3 at\n"
              "                  293.15 K and 101325 Pa), so particle masses are the gas's own\n"
              "  saturation      water over liquid: Wagner & Pruss (IAPWS-95) from 273.16 K, Murphy & Koop (2005)\n"
              "                  below\n");
  std::printf("\nMaterials (scene: \"colliders\": [{\"material\": \"...\", ...}]):\n");
  for (const auto& p : material_presets()) {
    std::printf("  %s: %s\n", p.name.c_str(), p.description.c_str());
    print_values(p.values);
  }
  return exit_ok;
}

}  // namespace

void add_presets(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("presets", "List the built-in compositions and materials");
  cmd->callback([&exit_code] { exit_code = presets(); });
}

}  // namespace wisp::cli
