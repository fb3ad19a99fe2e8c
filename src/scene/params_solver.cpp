// The domain, ambient and solver sections (docs/scene-format.md, "domain",
// "ambient", "solver"). Rows are in the order the loader reads them.
#include "wisp/params.h"
#include "wisp/scene.h"

namespace wisp::params {
namespace {

constexpr std::string_view kBoundary[] = {"open", "closed"};
constexpr std::string_view kNeighbours[] = {"exact", "cell_average"};
constexpr std::string_view kPressureSolvers[] = {"wcsph", "dfsph"};

// The schema of domain.faces: six optional faces, each a word or an inflow.
constexpr std::string_view kFacesSchema = R"({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "x_min": {"$ref": "#/$defs/face"}, "x_max": {"$ref": "#/$defs/face"},
    "y_min": {"$ref": "#/$defs/face"}, "y_max": {"$ref": "#/$defs/face"},
    "z_min": {"$ref": "#/$defs/face"}, "z_max": {"$ref": "#/$defs/face"}
  }})";

using D = DomainDef;
constexpr Param kDomain[] = {
    param<&D::min>("min", "m", "lower corner").slider(-1e4f, 1e4f).with(kOnReset),
    param<&D::max>("max", "m", "upper corner").note("> `min` on every axis").slider(-1e4f, 1e4f).with(kOnReset),
    param<&D::boundary>("boundary", "", "`open`: a particle outside the box is removed. `closed`: the box's six faces are walls.")
        .choices(kBoundary).with(kOnReset),
    custom("faces", "object", "",
           "each face on its own: `x_min`, `x_max`, `y_min`, `y_max`, `z_min`, `z_max`, each `\"wall\"`, "
           "`\"outflow\"` (particles leave at the ambient pressure) or `{\"type\": \"inflow\", \"velocity\": "
           "[vx, vy, vz]}` (air enters at that velocity and the ambient temperature; `ambient.air` only). Faces "
           "not given follow `boundary` (`open`: outflow, `closed`: wall)")
        .fragment(kFacesSchema).with(kOnReset | kNoPanel).default_note("every face as `boundary` says"),
    param<&D::friction>("friction", "1", "Coulomb friction coefficient of the walls (0 = slip). Used only when `closed`.")
        .range(at_least(0)).slider(0, 10),
    param<&D::restitution>("restitution", "1", "fraction of the normal velocity kept after a wall hit. Used only when `closed`.")
        .range(between(0, 1)),
};

using A = AmbientDef;
constexpr Param kAmbient[] = {
    param<&A::temperature>("temperature", "K", "air temperature T_ambient; buoyancy and cooling are relative to it")
        .range(above(0)).slider(1, 5000),
    param<&A::pressure>("pressure", "Pa", "ambient pressure p; sets the ideal-gas densities of the air and of each composition's gas")
        .range(between(1000, 1e7)).slider(1000, 1e7f, true),
    param<&A::gravity>("gravity", "m/s²", "gravitational acceleration g").slider(-1000, 1000),
    param<&A::wind>("wind", "m/s", "air velocity; drag and damping relax particles toward it (not in air mode: "
                    "wind there enters through an inflow face)").slider(-1000, 1000),
    param<&A::air>("air", "",
                   "air mode: the domain's free volume is filled with particles of the composition `air` as well, "
                   "and the smoke moves through them, see [Air mode](#air-mode)")
        .with(kOnReset),
    param<&A::air_band>("air_band", "m",
                        "air mode: only the air within this distance of the smoke is simulated, the still air "
                        "beyond it left out (0: the whole domain), see [A band of air](#a-band-of-air)")
        .range(at_least(0)).with(kOnReset),
};

using T = TurbulenceDef;
constexpr Param kTurbulence[] = {
    param<&T::amplitude>("amplitude", "m/s²", "strength (0 = off)").range(at_least(0)).slider(0, 1000),
    param<&T::scale>("scale", "m", "length scale of the eddies").range(above(0)).slider(1e-4f, 100, true),
    param<&T::frequency>("frequency", "1/s", "how fast the field changes (0 = frozen)").range(at_least(0)).slider(0, 1000),
    param<&T::seed>("seed", "", "picks the noise field").range(between(0, 4294967295.0)),
};

using F = DfsphDef;
constexpr Param kDfsph[] = {
    param<&F::max_density_error>("max_density_error", "1",
                                 "mean compression the density solve may leave, fraction of rest density")
        .range(between(1e-6, 0.5)).slider(1e-6f, 0.5f, true),
    param<&F::max_divergence_error>("max_divergence_error", "1",
                                    "mean compression rate the divergence solve may leave, fraction of rest density per step")
        .range(between(1e-6, 0.5)).slider(1e-6f, 0.5f, true),
    param<&F::max_iterations>("max_iterations", "", "most iterations of each solve per step").range(between(1, 10000)),
};

// Two forms, {"fixed": s} or {"max": s, "cfl": c}: read in load.cpp.
using TS = TimeStepDef;
constexpr Param kTimeStep[] = {
    param<&TS::fixed>("fixed", "s", "the step, in the fixed form").range(above(0))
        .derived("(required in this form)").note("at most 1/`output.fps`").slider(1e-6f, 1, true),
    param<&TS::max>("max", "s", "upper bound on the step, in the adaptive form").range(above(0)).slider(1e-6f, 1, true),
    param<&TS::cfl>("cfl", "1", "Courant number, in the adaptive form").range({0, 1, true, false}).slider(0.01f, 1),
};

}  // namespace

constexpr Table kTurbulenceTable{"solver.turbulence", "Curl-noise turbulence: a divergence-free stirring acceleration.",
                                 kTurbulence, &detail::defaults_of<TurbulenceDef>};
constexpr Table kDfsphTable{"solver.dfsph", "Settings of the dfsph pressure solver (read, and ignored, with wcsph).",
                            kDfsph, &detail::defaults_of<DfsphDef>};
constexpr Table kTimeStepTable{"solver.time_step", "Either {\"fixed\": s} or {\"max\": s, \"cfl\": c} (adaptive, the default).",
                               kTimeStep, &detail::defaults_of<TimeStepDef>};

namespace {

// The schema of time_step: one form or the other.
constexpr std::string_view kTimeStepSchema = R"({
  "description": "Either {\"fixed\": s} or {\"max\": s, \"cfl\": c} (adaptive, the default). Absent or {} means adaptive with max 0.004 s and cfl 0.4.",
  "oneOf": [
    {"type": "object", "description": "A fixed step, shortened where needed so that whole steps fill each frame interval.",
     "properties": {"fixed": {"$key": "solver.time_step.fixed"}}, "required": ["fixed"], "additionalProperties": false},
    {"type": "object", "description": "An adaptive step: the smallest of max, the CFL limit cfl * h / (sqrt(stiffness) + |v|max), and the force, viscosity and conduction limits.",
     "properties": {"max": {"$key": "solver.time_step.max"}, "cfl": {"$key": "solver.time_step.cfl"}}, "additionalProperties": false}
  ]})";

using S = SolverDef;
constexpr Param kSolver[] = {
    param<&S::particle_spacing>("particle_spacing", "m", "lattice spacing of emitted particles")
        .range(above(0)).with(kRequired | kOnReset).note("at most half the domain's smallest side").slider(1e-4f, 1, true),
    param<&S::smoothing_ratio>("smoothing_ratio", "1", "h = ratio × spacing").range(between(0.5, 4)).with(kOnReset),
    param<&S::rest_density>("rest_density", "kg/m³",
                            "the SPH density of ambient air. A particle's mass is rest_density × spacing³ × (its gas's "
                            "density / the air's) at emission, and its rest density ρ0 is its mass / spacing³. Left out, "
                            "the masses are the gas's own; a value given here scales every mass and density (the flow is "
                            "the same), and wall heat still uses the gas's own heat capacity.")
        .range(above(0)).derived("the ambient air's p M / (R T): `1.2041098` at 293.15 K and 101325 Pa")
        .slider(1e-3f, 1e3f, true),
    param<&S::stiffness>("stiffness", "m²/s²", "k in p = k (ρ − ρ0)").range(above(0)).slider(1e-2f, 1e5f, true),
    param<&S::clamp_pressure>("clamp_pressure", "", "use p = max(p, 0)"),
    param<&S::viscosity>("viscosity", "m²/s", "kinematic viscosity ν").range(at_least(0)).slider(0, 10),
    param<&S::thermal_diffusivity>("thermal_diffusivity", "m²/s",
                                   "effective heat conduction α between particles; each composition adds its own")
        .range(at_least(0)).slider(0, 1),
    param<&S::cooling_rate>("cooling_rate", "1/s", "relaxation of T toward ambient, for compositions that do not set their own")
        .range(at_least(0)).slider(0, 100),
    param<&S::mixing_diffusivity>("mixing_diffusivity", "m²/s",
                                  "effective diffusivity with which species and aerosol fractions mix between neighbouring particles")
        .range(at_least(0)).slider(0, 1),
    param<&S::drag>("drag", "1/s", "relaxation of v toward the wind").range(at_least(0)).slider(0, 100),
    param<&S::vorticity_confinement>("vorticity_confinement", "1/s", "ε of vorticity confinement").range(at_least(0)).slider(0, 100),
    param<&S::damping>("damping", "1", "vorticity damping").range(at_least(0)).slider(0, 100),
    param<&S::buoyancy_scale>("buoyancy_scale", "1", "multiplier on the buoyancy").slider(-100, 100),
    param<&S::max_speed>("max_speed", "m/s", "a faster particle means the run diverged").range(above(0)).slider(1e-2f, 1e5f, true),
    param<&S::max_particles>("max_particles", "",
                             "at most this many particles alive: emitters, and particles that split as they entrain air, "
                             "make no new ones beyond it. The first time it is reached, `run` prints one warning (`wisp: "
                             "warning: SCENE: emission stopped at t = ... s: ...`) and the run goes on. A burst that does "
                             "not fit whole takes an even subset of its lattice, spread through its whole shape, and its "
                             "warning says how many it had, how many were alive and how many it made")
        .range(between(1, 4000000000.0)),
    section<&S::turbulence>("turbulence", kTurbulenceTable, "curl-noise stirring")
        .default_note("see [turbulence](#solverturbulence)"),
    param<&S::neighbours>("neighbours", "", "how neighbour sums are formed").choices(kNeighbours),
    param<&S::pressure_solver>("pressure_solver", "", "how pressure is found, see [pressure_solver](#solverpressure_solver)")
        .choices(kPressureSolvers),
    section<&S::dfsph>("dfsph", kDfsphTable, "settings of the `\"dfsph\"` solver")
        .default_note("see [pressure_solver](#solverpressure_solver)"),
    section<&S::time_step>("time_step", kTimeStepTable, "fixed or adaptive step")
        .with(kCustom).fragment(kTimeStepSchema).default_note("`{\"max\": 0.004, \"cfl\": 0.4}`")
        .note("see [time_step](#solvertime_step)"),
};

}  // namespace

constexpr Table kDomainTable{"domain", "The box in which particles are simulated.", kDomain, &detail::defaults_of<DomainDef>};
constexpr Table kAmbientTable{"ambient", "The still air the smoke lives in.", kAmbient, &detail::defaults_of<AmbientDef>};
constexpr Table kSolverTable{"solver", "The SPH solver. Only particle_spacing is required.", kSolver,
                             &detail::defaults_of<SolverDef>};

const Table& domain_table() { return kDomainTable; }
const Table& ambient_table() { return kAmbientTable; }
const Table& solver_table() { return kSolverTable; }
const Table& turbulence_table() { return kTurbulenceTable; }
const Table& dfsph_table() { return kDfsphTable; }
const Table& time_step_table() { return kTimeStepTable; }

}  // namespace wisp::params
