// The scene's lists: compositions (and their aerosol), emitters, colliders
// (their material and motion). Rows are in the order the loader reads them;
// the rows marked custom are read beside the walk (load.cpp, load_colliders.cpp).
#include <string>
#include <vector>

#include "wisp/gas.h"
#include "wisp/params.h"
#include "wisp/presets.h"
#include "wisp/scene.h"

namespace wisp::params {
namespace {

std::vector<std::string> species_names() {
  std::vector<std::string> names;
  for (const GasSpecies& g : gas_species()) names.emplace_back(g.name);
  return names;
}
std::vector<std::string> composition_preset_names() {
  std::vector<std::string> names;
  for (const auto& p : composition_presets()) names.push_back(p.name);
  return names;
}
std::vector<std::string> material_preset_names() {
  std::vector<std::string> names;
  for (const auto& m : material_presets()) names.push_back(m.name);
  return names;
}

constexpr std::string_view kEmitModes[] = {"continuous", "burst"};
constexpr std::string_view kRoles[] = {"obstacle", "container"};
constexpr std::string_view kInterpolations[] = {"linear", "smooth"};

using AE = AerosolDef;
constexpr Param kAerosol[] = {
    param<&AE::loading>("loading", "kg/kg", "kg of aerosol per kg of gas at the source").range(between(0, 10)),
    param<&AE::diameter>("diameter", "m", "particle diameter: sets the settling speed").range(between(1e-9, 1e-2))
        .slider(1e-9f, 1e-2f, true),
    param<&AE::density>("density", "kg/m³", "density of the particle material").range(between(1, 30000))
        .slider(1, 30000, true),
    param<&AE::evaporation_rate>("evaporation_rate", "1/s",
                                 "how fast the aerosol turns into gas. Water (`evaporates_to` `\"H2O\"`) relaxes toward "
                                 "saturation at the particle's temperature at this rate: droplets condense from "
                                 "supersaturated vapour and evaporate into drier air. Any other aerosol evaporates at this "
                                 "rate, dA/dt = −rate A. A composition with a rate has aerosol (possibly none yet) even when "
                                 "its loading is 0, so that it can condense.")
        .range(at_least(0)).slider(0, 1000),
    param<&AE::evaporates_to>("evaporates_to", "", "the species the evaporated aerosol becomes").choices(&species_names),
};

}  // namespace

constexpr Table kAerosolTable{"composition.aerosol", "What the gas carries: droplets, soot or ash of one size.", kAerosol,
                              &detail::defaults_of<AerosolDef>};

namespace {

constexpr std::string_view kSpeciesSchema = R"({
  "type": "object",
  "description": "The carrier gas as mass fractions of known species (the names listed), adding up to 1 (within 1e-3; normalised). Not with molar_mass.",
  "propertyNames": {"enum": "$names"},
  "additionalProperties": {"type": "number", "minimum": 0, "maximum": 1, "description": "mass fraction of the species"},
  "minProperties": 1,
  "default": {"air": 1}})";

using C = CompositionDef;
constexpr Param kComposition[] = {
    custom("preset", "string", "", "a built-in composition to start from. Keys given next to it override its values.")
        .choices(&composition_preset_names).derived("none").note("a name `wisp presets` lists (see below)"),
    custom("species", "object", "mass fraction", "the carrier gas as mass fractions of species. Not with `molar_mass`.")
        .choices(&species_names).fragment(kSpeciesSchema).default_note("`{\"air\": 1}`")
        .note("names from the table below; fractions 0 to 1 that add up to 1 (within 1e-3; normalised)"),
    param<&C::molar_mass>("molar_mass", "kg/mol",
                          "the carrier gas given by its molar mass alone; it is then one species, `\"<name>_gas\"`. Not "
                          "with `species`.")
        .range(between(0.002, 1.0)).with(kCustom).derived("none"),
    param<&C::temperature>("temperature", "K", "temperature at the source; the emitters of this composition default to it")
        .range(above(0)).derived("`ambient.temperature`").slider(1, 5000),
    param<&C::cooling_rate>("cooling_rate", "1/s",
                            "dT/dt = −rate (T − T_ambient): radiation, and mixing the scene does not resolve")
        .range(at_least(0)).derived("`solver.cooling_rate`").slider(0, 100),
    param<&C::thermal_diffusivity>("thermal_diffusivity", "m²/s",
                                   "molecular thermal diffusivity, added to `solver.thermal_diffusivity` (a pair of "
                                   "particles uses the mean of theirs)")
        .range(at_least(0)).slider(0, 1),
    param<&C::entrainment>("entrainment", "1",
                           "entrainment coefficient α (Morton, Taylor & Turner 1956), see [Entrainment](#entrainment)")
        .range(between(0, 1)),
    section<&C::aerosol>("aerosol", kAerosolTable, "what the gas carries").default_note("see below"),
    param<&C::color>("color", "linear RGB",
                     "the aerosol's colour; previews with `\"preview_color\": \"composition\"` use it")
        .range(between(0, 1)),
    param<&C::albedo>("albedo", "1", "single-scattering albedo of the aerosol, for viewers and renderers").range(between(0, 1)),
    param<&C::extinction>("extinction", "m²/kg", "mass extinction coefficient of the aerosol, for viewers and renderers")
        .range(at_least(0)).slider(0, 1e6f),
    param<&C::lifetime>("lifetime", "s", "the lifetime the emitters of this composition default to")
        .range(above(0)).slider(1e-3f, 1e5f, true),
    param<&C::fade_in>("fade_in", "s", "the visible amount (the frame files' `visibility`) rises from 0 to 1 over this age")
        .range(at_least(0)).slider(0, 1e4f),
    param<&C::fade_out>("fade_out", "s", "the visible amount falls to 0 over this time before the lifetime ends")
        .range(at_least(0)).slider(0, 1e4f),
};

using E = EmitterDef;
constexpr Param kEmitter[] = {
    custom("composition", "string", "", "what the particles are made of")
        .derived("the first composition").note("a name in `compositions`"),
    param<&E::mode>("mode", "", "see below").choices(kEmitModes),
    custom("shape", "object", "", "where particles appear")
        .fragment(R"({"$ref": "#/$defs/emitter_shape", "default": {"type": "point", "center": [0, 0, 0]}})")
        .default_note("`{\"type\": \"point\", \"center\": [0, 0, 0]}`").note("an emitter shape"),
    param<&E::rate>("rate", "particles/s", "emission rate (continuous mode only)").range(between(0, 1e9))
        .slider(0, 1e9f, true),
    param<&E::velocity>("velocity", "m/s", "initial velocity").slider(-1000, 1000),
    param<&E::velocity_jitter>("velocity_jitter", "m/s", "radius of a uniform random ball added to each particle's velocity")
        .range(at_least(0)).slider(0, 100),
    param<&E::position_jitter>("position_jitter", "× spacing",
                               "radius of a uniform random ball added to each position, as a fraction of `particle_spacing`")
        .range(at_least(0)).slider(0, 10),
    param<&E::temperature>("temperature", "K", "initial temperature").range(above(0))
        .derived("the composition's `temperature`").slider(1, 5000),
    param<&E::lifetime>("lifetime", "s", "a particle is removed when its age reaches this").range(above(0))
        .derived("the composition's `lifetime`").slider(1e-3f, 1e5f, true),
    param<&E::start>("start", "s", "when emission starts (continuous), or the time of the burst").range(at_least(0))
        .slider(0, 1e6f),
    param<&E::stop>("stop", "s", "when emission stops (continuous mode only); null = never").range(at_least(0))
        .with(kCustom).typed("number or `null`").default_note("`null` (never)").note(">= `start`")
        .fragment(R"({"type": ["number", "null"], "minimum": 0, "default": null})"),
    param<&E::seed>("seed", "", "seed of the emitter's random numbers").range(between(0, 9.0e15))
        .derived("index + 1 (1, 2, 3, ...)"),
};

using M = MaterialDef;
constexpr Param kMaterial[] = {
    param<&M::friction>("friction", "1",
                        "Coulomb friction on impact: the tangential speed drops by this times the change in normal "
                        "speed, never reversing (0 = slip)")
        .range(at_least(0)).slider(0, 10),
    param<&M::roughness>("roughness", "1",
                         "wall skin friction in the contact layer (see below): 0 = slip, 1 = the flow along the wall "
                         "halves while it moves one spacing")
        .range(between(0, 1)),
    param<&M::restitution>("restitution", "1", "fraction of the normal speed kept on impact").range(between(0, 1)),
    param<&M::temperature>("temperature", "K",
                           "the wall's temperature; 0 = the ambient temperature (the resolved scene holds the number)")
        .range(at_least(0)).derived("`ambient.temperature`, unless the material sets one").slider(0, 5000),
    param<&M::heat_transfer>("heat_transfer", "W/(m² K)",
                             "convective heat transfer coefficient between the wall and the smoke touching it; 0 = insulated")
        .range(between(0, 1e5)),
    param<&M::deposition>("deposition", "1", "the fraction of the aerosol reaching the wall that sticks to it")
        .range(between(0, 1)),
    param<&M::porosity>("porosity", "1", "the fraction of particles that pass through the wall (a screen, a fabric, a grille)")
        .range(between(0, 1)),
    param<&M::pressure_loss>("pressure_loss", "1",
                             "the fraction of its speed (relative to the wall) a particle loses passing through")
        .range(between(0, 1)),
    param<&M::filtering>("filtering", "1",
                         "the fraction of its aerosol a particle leaves in the wall passing through (a charcoal filter)")
        .range(between(0, 1)),
};

using MO = MotionDef;
constexpr Param kMotion[] = {
    param<&MO::velocity>("velocity", "m/s", "constant linear velocity"),
    param<&MO::angular_velocity>("angular_velocity", "rad/s",
                                 "constant angular velocity about the pivot (right-handed, its direction the axis)"),
    param<&MO::pivot>("pivot", "m", "the point the collider turns about, at rest").with(kCustom)
        .derived("the shape's `center` (`point`, for a plane)"),
    custom("keyframes", "array", "",
           "poses at times, instead of the velocities: `[{\"time\": s, \"position\": [x, y, z], \"rotation\": {...}}, "
           "...]`, times increasing (up to 10 000); `position` (m, default `[0, 0, 0]`) is the offset from the rest pose, "
           "`rotation` (default none) is about the pivot. Before the first key and after the last the pose is held.")
        .derived("none"),
    param<&MO::interpolation>("interpolation", "",
                              "between keys: `\"linear\"` (positions linearly, rotations by slerp), or `\"smooth\"`, which "
                              "eases in and out of every key (smoothstep in time) so the collider starts and stops "
                              "without a jolt")
        .choices(kInterpolations),
};

}  // namespace

constexpr Table kMaterialTable{"material", "A collider's surface.", kMaterial, &detail::defaults_of<MaterialDef>};
constexpr Table kMotionTable{"collider.motion", "Kinematic motion of a collider: constant velocities, or keyframes.",
                             kMotion, &detail::defaults_of<MotionDef>};

namespace {

using CO = ColliderDef;
constexpr Param kCollider[] = {
    custom("shape", "object", "", "the solid").with(kRequired).note("a [collider shape](#collider-shapes)")
        .fragment(R"({"$ref": "#/$defs/collider_shape"})"),
    param<&CO::role>("role", "",
                     "obstacle: the fluid is outside the shape. container: the fluid is inside it, and everything "
                     "outside is solid.")
        .choices(kRoles),
    custom("material", "string", "",
           "a built-in material that sets every key below; a key given beside it overrides the material's value")
        .choices(&material_preset_names).default_note("`\"default\"`").note("a [material](#materials)")
        .fragment(R"({"enum": "$names", "default": "default"})"),
    section<&CO::material>("", kMaterialTable, "").with(kInline),
    section<&CO::motion>("motion", kMotionTable, "how the collider moves").with(kCustom).derived("none")
        .note("a [motion](#collider-motion)")
        .fragment(R"({"$ref": "#/$defs/motion",
                      "default": {"velocity": [0, 0, 0], "angular_velocity": [0, 0, 0], "interpolation": "linear"}})"),
};

}  // namespace

constexpr Table kCompositionTable{
    "composition",
    "One composition: the carrier gas, what it carries, and how it looks. Without a preset every key has the default "
    "shown; with one, the preset's values (wisp presets lists them) and keys given beside it override them.",
    kComposition, &detail::defaults_of<CompositionDef>};
constexpr Table kEmitterTable{"emitter", "One emitter.", kEmitter, &detail::defaults_of<EmitterDef>};
constexpr Table kColliderTable{
    "collider",
    "One collider: a solid, its surface material and its motion. Without a material its surface is the \"default\" "
    "material's, the defaults shown; with one, that material's values (wisp presets lists them), and keys given beside "
    "it override them.",
    kCollider, &detail::defaults_of<ColliderDef>};

const Table& composition_table() { return kCompositionTable; }
const Table& aerosol_table() { return kAerosolTable; }
const Table& emitter_table() { return kEmitterTable; }
const Table& collider_table() { return kColliderTable; }
const Table& material_table() { return kMaterialTable; }
const Table& motion_table() { return kMotionTable; }

}  // namespace wisp::params
