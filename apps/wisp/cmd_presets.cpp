// wisp presets: the built-in compositions and materials, with every value and its source.
#include <cstdio>
#include <string>

#include "commands.h"
#include "physics/gas.h"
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
    std::printf("  %-20s %.7g kg/mol   source: %s\n", std::string(g.name).c_str(), g.molar_mass,
                std::string(g.source).c_str());
  }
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
