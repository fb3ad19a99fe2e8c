// wisp-validation: runs the validation experiments (validation/experiments.h)
// on the scenes in scenes/validation/ and writes, into --out, one CSV per
// plot and summary.json with the measured figures. scripts/validate.sh runs
// it and draws the plots of docs/validation.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "wisp/gas.h"
#include "source_tree.h"
#include "validation/checks.h"
#include "validation/experiments.h"
#include "wisp/presets.h"
#include "wisp/scene_load.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

wisp::SceneDef load(const fs::path& dir, const char* name) {
  auto s = wisp::load_scene_file((dir / name).string());
  if (!s) throw std::runtime_error(s.error().text());
  return *s;
}

void write(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

int run(const fs::path& scenes, const fs::path& out, bool quick) {
  fs::create_directories(out);
  ordered_json summary;
  const double scale = quick ? 0.4 : 1.0;

  auto checks = wisp::validation::declared_checks();
  auto check = [&checks](const char* id) -> wisp::validation::Check& {
    return wisp::validation::find_check(checks, id);
  };

  std::printf("lone drops against Hinds...\n");
  {
    const std::vector<double> one_metre = {1.0};
    auto speed = [&](double d, double T, double p) {
      return wisp::validation::lone_drop_speeds(d, 1000, T, p, one_metre, 0, 5e-3).front();
    };
    check("settling_0.1um").set(speed(0.1e-6, 293.15, 101325));
    check("settling_1um").set(speed(1e-6, 293.15, 101325));
    check("settling_10um").set(speed(10e-6, 293.15, 101325));
    check("settling_100um").set(speed(100e-6, 293.15, 101325));
    check("settling_25kPa").set(speed(1e-6, 293.15, 25000));
    check("settling_400K").set(speed(10e-6, 400, 101325));
  }
  check("saturation_100C").set(wisp::water_saturation_pressure(373.15f));
  check("saturation_150C").set(wisp::water_saturation_pressure(423.15f));

  std::printf("rigid rotation, two slabs, a cold wall...\n");
  check("rigid_rotation").set(wisp::validation::rigid_rotation(1.0).largest_error);
  {
    const auto slabs = wisp::validation::composite_slabs(8e-3, 8e-4, 1.0);
    check("composite_slabs").set(slabs.largest_error);
    write(out / "composite_slabs.csv", slabs.profile.csv());
  }
  check("wall_cooling").set(wisp::validation::wall_cooling(1.0));

  std::printf("settling cloud...\n");
  wisp::validation::Series settling{{"diameter_m", "measured_m_per_s", "theory_m_per_s"}, {}};
  double cloud_worst = 0;
  for (double d : {0.3e-6, 1e-6, 3e-6, 10e-6, 30e-6, 50e-6, 100e-6, 200e-6, 500e-6}) {
    const double theory = wisp::validation::settling_theory(d, 1000);
    const double v = wisp::validation::cloud_fall_speed(d, 1000, std::min(1.0, 0.2 / theory));
    settling.rows.push_back({d, v, theory});
    summary["settling"].push_back({{"diameter_m", d}, {"measured", v}, {"theory", theory}});
    cloud_worst = std::max(cloud_worst, std::abs(v / theory - 1));
  }
  check("settling_cloud").set(cloud_worst);
  write(out / "settling.csv", settling.csv());

  std::printf("buoyancy of each preset...\n");
  wisp::validation::Series buoyancy{{"preset_index", "temperature_K", "measured_m_per_s2", "theory_m_per_s2"}, {}};
  int k = 0;
  double parcel_worst = 0;
  for (const auto& p : wisp::composition_presets()) {
    const double T = p.def.temperature > 0 ? p.def.temperature : 293.15;
    const double a = wisp::validation::parcel_acceleration(p.name, T);
    double inv_m = 0;
    for (const auto& f : p.def.species) inv_m += f.mass_fraction / wisp::find_gas_species(f.species)->molar_mass;
    const double ratio = (1 / inv_m) * 293.15 * (1 + p.def.aerosol.loading) / (0.028965 * T);
    const double theory = -9.81 * (1 - 1 / ratio);
    buoyancy.rows.push_back({double(k++), T, a, theory});
    parcel_worst = std::max(parcel_worst, std::abs(a - theory) / 9.81);
    summary["buoyancy"][p.name] = {{"temperature_K", T}, {"measured", a}, {"theory", theory}};
  }
  write(out / "buoyancy.csv", buoyancy.csv());
  check("lone_parcel").set(parcel_worst);

  std::printf("density of each preset...\n");
  {
    // One block per preset (gnuplot's "index"), blank lines between.
    double density_worst = 0;
    std::string text = "# temperature_K,measured_kg_per_m3,theory_kg_per_m3, one block per preset in wisp presets order\n";
    for (const auto& p : wisp::composition_presets()) {
      double inv_m = 0;
      for (const auto& f : p.def.species) inv_m += f.mass_fraction / wisp::find_gas_species(f.species)->molar_mass;
      for (double T : {200.0, 260.0, 293.15, 373.15, 450.0, 600.0, 800.0, 1000.0, 1200.0}) {
        const double theory = 101325 / inv_m / (wisp::kGasConstant * T) * (1 + p.def.aerosol.loading);
        const double measured = wisp::validation::parcel_density(p.name, T);
        text += fmt::format("{},{:.9g},{:.9g}\n", T, measured, theory);
        summary["density"][p.name].push_back({{"temperature_K", T}, {"measured", measured}, {"theory", theory}});
        density_worst = std::max(density_worst, std::abs(measured / theory - 1));
      }
      text += "\n\n";
    }
    write(out / "density.csv", text);
    check("preset_density").set(density_worst);
  }

  std::printf("mixing...\n");
  const auto mx = wisp::validation::mixing(load(scenes, "mixing.json"), 3.0 * scale);
  write(out / "mixing.csv", mx.history.csv());
  summary["mixing"] = {{"largest_drift", mx.largest_drift}, {"mixed_share", mx.history.rows.back().back()}};
  check("mixing_drift").set(mx.largest_drift);

  std::printf("gravity current...\n");
  const auto gc = wisp::validation::gravity_current(load(scenes, "gravity_current.json"), 3.0 * scale + 0.6);
  write(out / "gravity_current.csv", gc.front.csv());
  check("gravity_current").set(gc.froude_lock);
  {
    // Ritter's front, 2 sqrt(g' H), through the fitted line's origin.
    wisp::validation::Series theory{{"time_s", "front_m"}, {}};
    const double u = 2 * std::sqrt(gc.reduced_gravity * gc.lock_height);
    for (const auto& row : gc.front.rows) theory.rows.push_back({row[0], gc.intercept + u * row[0]});
    write(out / "gravity_current_theory.csv", theory.csv());
  }
  summary["gravity_current"] = {{"reduced_gravity", gc.reduced_gravity}, {"lock_height", gc.lock_height},
                                {"depth", gc.depth}, {"speed", gc.speed}, {"froude", gc.froude},
                                {"froude_lock", gc.froude_lock}};

  std::printf("two layers...\n");
  const auto tl = wisp::validation::two_layer(load(scenes, "two_layer.json"), 5.0);
  write(out / "two_layer.csv", tl.history.csv());
  summary["two_layer"] = {{"interface", tl.interface}, {"largest_crossing", tl.largest_crossing},
                          {"largest_move", tl.largest_move}};
  check("two_layer_crossing").set(tl.largest_crossing);

  std::printf("plume...\n");
  const auto pl = wisp::validation::plume(load(scenes, "plume.json"), 10.0 * scale, 5.0 * scale);
  write(out / "plume.csv", pl.profile.csv());
  {
    // Morton, Taylor & Turner with alpha = 0.1, from the measured radius at the source.
    wisp::validation::Series theory{{"height_m", "tophat_radius_m"}, {}};
    const double b0 = pl.profile.rows.front()[1], z0 = pl.profile.rows.front()[0];
    for (const auto& row : pl.profile.rows) theory.rows.push_back({row[0], b0 + 1.2 * 0.1 * (row[0] - z0)});
    write(out / "plume_theory.csv", theory.csv());
  }
  summary["plume"] = {{"spreading_rate", pl.spreading_rate}, {"virtual_origin", pl.origin}, {"alpha", pl.alpha}};
  check("plume_spreading").set(pl.spreading_rate);

  std::printf("thermal...\n");
  const auto th = wisp::validation::thermal(load(scenes, "thermal.json"), 3.0 * scale);
  write(out / "thermal.csv", th.path.csv());
  {
    // r = 0.25 z from the burst's own height and radius (Turner 1973).
    wisp::validation::Series theory{{"height_m", "radius_m"}, {}};
    const double z0 = th.path.rows.front()[1], r0 = th.path.rows.front()[2];
    for (const auto& row : th.path.rows) theory.rows.push_back({row[1], r0 + 0.25 * (row[1] - z0)});
    write(out / "thermal_theory.csv", theory.csv());
  }
  summary["thermal"] = {{"radius_over_height", th.radius_over_height}, {"height_exponent", th.height_exponent}};
  check("thermal_spreading").set(th.radius_over_height);
  check("thermal_rise").set(th.height_exponent);

  std::printf("still air...\n");
  const auto sa = wisp::validation::still_air(load(scenes, "still_air_1m.json"), 10.0 * scale);
  write(out / "still_air.csv", sa.history.csv());
  check("still_air_speed").set(sa.largest_speed);
  check("still_air_density").set(sa.mean_density_error);
  check("still_air_walls").set(sa.worst_wall_layer);
  summary["still_air"] = {{"largest_speed", sa.largest_speed}, {"mean_density_error", sa.mean_density_error},
                          {"worst_wall_layer", sa.worst_wall_layer}};

  std::printf("gravity current in air...\n");
  const auto gca = wisp::validation::gravity_current(load(scenes, "gravity_current_air.json"), 6.0 * scale);
  write(out / "gravity_current_air.csv", gca.front.csv());
  check("gravity_current_air").set(gca.froude_lock);
  {
    // The band's two ends, Fr_H = 0.42 and 0.52, through the fitted line's origin.
    wisp::validation::Series theory{{"time_s", "front_low_m", "front_high_m"}, {}};
    const double u = std::sqrt(gca.reduced_gravity * gca.lock_height);
    for (const auto& row : gca.front.rows) {
      theory.rows.push_back({row[0], gca.intercept + 0.42 * u * row[0], gca.intercept + 0.52 * u * row[0]});
    }
    write(out / "gravity_current_air_theory.csv", theory.csv());
  }
  summary["gravity_current_air"] = {{"reduced_gravity", gca.reduced_gravity}, {"lock_height", gca.lock_height},
                                    {"depth", gca.depth}, {"speed", gca.speed}, {"froude_lock", gca.froude_lock},
                                    {"return_flow", gca.return_flow}};

  std::printf("thermal in air...\n");
  const auto tha = wisp::validation::thermal(load(scenes, "thermal_air.json"), 2.0 * scale);
  write(out / "thermal_air.csv", tha.path.csv());
  summary["thermal_air"] = {{"radius_over_height", tha.radius_over_height},
                            {"height_exponent", tha.height_exponent}};
  {
    // z - z0 = c t^(1/2) through the first sample of the fit's window (2 initial radii up).
    const double z0 = tha.path.rows.front()[1], r0 = tha.path.rows.front()[2];
    double c = 0;
    for (const auto& row : tha.path.rows) {
      if (row[0] > 0 && row[1] - z0 >= 2 * r0) { c = (row[1] - z0) / std::sqrt(row[0]); break; }
    }
    wisp::validation::Series theory{{"time_s", "rise_m"}, {}};
    for (const auto& row : tha.path.rows) {
      if (row[0] > 0) theory.rows.push_back({row[0], c * std::sqrt(row[0])});
    }
    write(out / "thermal_air_theory.csv", theory.csv());
  }
  check("thermal_air_spreading").set(tha.radius_over_height);
  check("thermal_air_rise").set(tha.height_exponent);

  std::printf("plume in air...\n");
  const auto pla = wisp::validation::plume(load(scenes, "plume_air.json"), 6.0 * scale, 3.0 * scale);
  write(out / "plume_air.csv", pla.profile.csv());
  summary["plume_air"] = {{"spreading_rate", pla.spreading_rate}, {"virtual_origin", pla.origin},
                          {"alpha", pla.alpha}, {"velocity_exponent", pla.velocity_exponent}};
  check("plume_air_entrainment").set(pla.alpha);
  check("plume_air_velocity").set(pla.velocity_exponent);

  for (const auto& c : checks) {
    summary["checks"].push_back({{"id", c.id}, {"reference", c.reference}, {"low", c.low}, {"high", c.high},
                                 {"measured", c.measured}, {"passed", c.passed()}});
  }
  write(out / "checks.md", wisp::validation::checks_markdown(checks));

  write(out / "summary.json", summary.dump(2) + "\n");
  std::printf("%s\n", summary.dump(2).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs wisp's validation experiments and writes their figures"};
  std::string scenes = std::string(wisp::source_dir()) + "/scenes/validation", out = "validation-out";
  bool quick = false;
  app.add_option("--scenes", scenes, "Folder of the validation scenes")->check(CLI::ExistingDirectory);
  app.add_option("--out", out, "Folder for the CSV files and summary.json");
  app.add_flag("--quick", quick, "Shorter runs (for a quick look; the docs use the full ones)");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(scenes, out, quick);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wisp-validation: %s\n", e.what());
    return 1;
  }
}
