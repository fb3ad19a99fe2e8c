#include "validation/checks.h"

#include <stdexcept>

#include <fmt/format.h>

namespace wisp::validation {

std::vector<Check> declared_checks() {
  using K = CheckKind;
  return {
      {"settling_0.1um", K::validation, "Lone 0.1 um drops (1000 kg/m3) fall in still air at 20 C, 1 atm", "m/s",
       8.6e-7, 8.6e-7 * 0.97, 8.6e-7 * 1.03, "Hinds (1999), Aerosol Technology, Appendix A11",
       "3%: the slip correction's constants differ between authors by up to 1.5% at 0.1 um"},
      {"settling_1um", K::validation, "Lone 1 um drops, as above", "m/s", 3.5e-5, 3.5e-5 * 0.97, 3.5e-5 * 1.03,
       "Hinds (1999), Appendix A11", "3%, as above"},
      {"settling_10um", K::validation, "Lone 10 um drops, as above", "m/s", 3.06e-3, 3.06e-3 * 0.97,
       3.06e-3 * 1.03, "Hinds (1999), Appendix A11", "3%, as above"},
      {"settling_100um", K::validation, "Lone 100 um drops, as above (Re about 1.7)", "m/s", 0.25, 0.25 * 0.97,
       0.25 * 1.03, "Hinds (1999), Appendix A11", "3%, as above"},
      {"settling_25kPa", K::validation, "Lone 1 um drops at 25 kPa, 20 C", "m/s", 5.117e-5, 5.117e-5 * 0.97,
       5.117e-5 * 1.03,
       "Stokes-Cunningham with the mean free path of Hinds eq. 2.28 (0.2675 um) and mu = 1.81e-5 Pa s (Hinds "
       "Appendix A4)", "3%, as above"},
      {"settling_400K", K::validation, "Lone 10 um drops at 400 K, 1 atm", "m/s", 2.424e-3, 2.424e-3 * 0.97,
       2.424e-3 * 1.03,
       "Stokes-Cunningham with mu(400 K) = 2.301e-5 Pa s (Incropera & DeWitt, Table A.4) and Hinds eq. 2.28",
       "3%, as above"},
      {"saturation_100C", K::validation, "Saturation vapour pressure of water at 100 C", "Pa", 101418,
       101418 * 0.999, 101418 * 1.001, "IAPWS-95 (Wagner & Pruss 2002, Table 13.1)", "0.1%"},
      {"saturation_150C", K::validation, "Saturation vapour pressure of water at 150 C", "Pa", 476160,
       476160 * 0.999, 476160 * 1.001, "IAPWS-95 (Wagner & Pruss 2002, Table 13.1)", "0.1%"},
      {"rigid_rotation", K::validation,
       "Vorticity of a rigid rotation at 1 rad/s, 0.4 m cube, largest error in the interior, over 2 Omega", "", 0,
       0, 0.02, "curl (Omega x x) = 2 Omega", "2%: the kernel's discretisation error on a lattice"},
      {"composite_slabs", K::validation,
       "Heat across slabs of diffusivity 8e-3 and 8e-4 m2/s after 1 s, largest error over T1 - T2", "", 0, 0, 0.03,
       "two semi-infinite media in contact (Carslaw & Jaeger 1959, section 2.15)",
       "3%: the cubic spline's conduction on a 2 cm lattice over diffusion lengths of 6-18 cm"},
      {"wall_cooling", K::validation,
       "A lone 400 K particle over a 250 K wall (h = 5 W/m2K): T - T_w after 1 s, over Newton's value", "", 1,
       0.99, 1.01,
       "Newton cooling of the gas it stands for: rate h / (rho c_p s), rho = p M / (R T) = 0.882 kg/m3, c_p = 1007 "
       "J/(kg K) (Incropera & DeWitt, Table A.4)", "1%"},
      {"gravity_current", K::validation,
       "Dry-ice fog from a lock 0.1 m deep, drag 0: front speed over sqrt(g' H), g' = g (1 - rho_a / rho_p) as "
       "applied", "", 2.0, 1.6, 2.4,
       "dam break into vacuum (Ritter 1892: front at 2 sqrt(g' H)); no ambient air is simulated, so Benjamin's "
       "(1968) Fr_H = 0.5 does not apply yet",
       "20%: bed friction and the coarse tip of a particle front slow it (SPH dam breaks, Monaghan 1994)"},
      {"plume_spreading", K::validation,
       "Plume from a 360 K disc, turbulence 0, entrainment 0.1: db/dz of the top-hat radius from 0.3 m (5 source "
       "radii) to 1.6 m", "", 0.12, 0.096, 0.144, "Morton, Taylor & Turner (1956): db/dz = 6 alpha / 5",
       "alpha 0.08-0.12 in experiments"},
      {"thermal_spreading", K::validation, "Thermal (mushroom_burst, drag and turbulence 0): dr/dz over its rise",
       "", 0.25, 0.2, 0.3, "Scorer (1957); Turner (1973): r about 0.25 z", "0.2-0.3, the spread of the experiments"},
      {"thermal_rise", K::validation, "Thermal, as above: n in z - z0 ~ t^n", "", 0.5, 0.4, 0.6,
       "a thermal of fixed buoyancy, z ~ (B t^2)^(1/4) (Turner 1973)", "0.1"},
      {"still_air_speed", K::validation,
       "Air mode: still air in a closed 1 m box at 4 cm for 10 s, from rest: largest speed at the end", "m/s", 0.0,
       0.0, 1e-3, "a fluid at rest in hydrostatic balance stays at rest", "1 mm/s, fixed by the ambient-air issue"},
      {"still_air_density", K::validation, "Air mode: the still box, as above: mean |density error| at the end", "",
       0.0, 0.0, 1e-3, "incompressibility", "0.1 %, fixed by the ambient-air issue"},
      {"still_air_walls", K::validation,
       "Air mode: the still box, as above: largest mean density error of the layers at the floor, ceiling and "
       "walls", "", 0.0, 0.0, 0.01, "no layering at rest", "1 %, fixed by the ambient-air issue"},
      {"gravity_current_air", K::validation,
       "Air mode: a full-depth lock of air 20 K colder, 0.15 m deep, drag and turbulence 0: front speed over "
       "sqrt(g' H)", "", 0.47, 0.42, 0.52,
       "Shin, Dalziel & Linden (2004); Huppert & Simpson (1980): Fr_H about 0.5 for a full-depth lock, 0.42-0.52 "
       "measured", "the spread of the experiments, fixed by the ambient-air issue"},
      {"thermal_air_spreading", K::validation,
       "Air mode: a thermal (a sphere 30 % lighter than the air) from rest: dr/dz over its rise from 2 to 8 initial "
       "radii", "", 0.25, 0.17, 0.33, "Scorer (1957); Turner (1973)",
       "the spread of the experiments, fixed by the ambient-air issue"},
      {"thermal_air_rise", K::validation, "Air mode: the thermal, as above: n in z - z0 ~ t^n", "", 0.5, 0.4, 0.6,
       "a thermal of fixed buoyancy, z ~ (B t^2)^(1/4) (Turner 1973)", "0.1, fixed by the ambient-air issue"},
      {"plume_air_entrainment", K::validation,
       "Air mode: plume from a 360 K disc 0.1 m across, turbulence 0: top-hat entrainment coefficient 5/6 db/dz "
       "from 5 source diameters to 80 % of the domain's height", "", 0.1, 0.08, 0.12,
       "Morton, Taylor & Turner (1956)", "alpha 0.08-0.12 in experiments, fixed by the ambient-air issue"},
      {"plume_air_velocity", K::validation,
       "Air mode: the plume, as above: m in centreline velocity ~ (z - z_v)^m", "", -1.0 / 3, -0.42, -0.25,
       "Morton, Taylor & Turner (1956): w ~ z^(-1/3)", "fixed by the ambient-air issue"},
      {"mixing_drift", K::invariant,
       "Fog and wood smoke stirred in a closed box for 3 s: largest relative drift of any species' or aerosol's total",
       "", 0, 0, 1e-6, "conservation: the exchange is antisymmetric", "1e-6: float round-off over the run"},
      {"two_layer_crossing", K::invariant,
       "Dry-ice fog under warm smoke at rest for 5 s: furthest any particle crosses the interface", "m", 0, 0, 0.04,
       "a stable stratification at rest stays at rest", "2 spacings"},
      {"settling_cloud", K::unit,
       "A settling cloud at the origin against the code's own settling law, largest relative difference over 0.3-500 "
       "um", "", 0, 0, 0.02, "wisp/settling.h, rewritten", "2%"},
      {"preset_density", K::unit,
       "Each preset's particle density at 200-1200 K against p M / (R T) (1 + loading), largest relative difference",
       "", 0, 0, 1e-6, "the ideal-gas law the code applies, rewritten", "1e-6: float round-off"},
      {"lone_parcel", K::unit,
       "A lone parcel of each preset accelerates at g (1 - rho_a / rho_p): largest difference over g", "", 0, 0,
       0.01, "the buoyancy the code applies, rewritten", "1% of g"},
  };
}

Check& find_check(std::vector<Check>& checks, const std::string& id) {
  for (Check& c : checks) {
    if (c.id == id) return c;
  }
  throw std::runtime_error("no validation check " + id);
}

namespace {

const char* kind_name(CheckKind k) {
  switch (k) {
    case CheckKind::validation: return "validation";
    case CheckKind::invariant: return "invariant";
    case CheckKind::unit: return "unit test";
  }
  return "";
}

std::string band(const Check& c) {
  if (c.low == 0 && c.reference == 0) return fmt::format("at most {:.4g}", c.high);
  return fmt::format("{:.4g} to {:.4g}", c.low, c.high);
}

}  // namespace

std::string checks_markdown(const std::vector<Check>& checks) {
  std::string s =
      "| check | kind | reference | source | pass band | tolerance | measured | result |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const Check& c : checks) {
    const std::string unit = c.unit.empty() ? "" : " " + c.unit;
    s += fmt::format("| {} | {} | {:.4g}{} | {} | {}{} | {} | {} | {} |\n", c.what, kind_name(c.kind), c.reference,
                     unit, c.source, band(c), unit, c.tolerance,
                     c.measured_set ? fmt::format("{:.4g}{}", c.measured, unit) : std::string("not run"),
                     c.passed() ? "pass" : "**fail**");
  }
  return s;
}

}  // namespace wisp::validation
