// The built-in compositions and materials. Each value is set through a
// helper that also records it, as a scene would write it, with its source,
// so `wisp presets` and docs/scene-format.md list exactly what a scene gets.
// Values marked "estimate" are reasoned from the cited physics, not measured.
#include "wisp/presets.h"

#include <fmt/format.h>

namespace wisp {
namespace {

class CompositionBuilder {
 public:
  CompositionBuilder(std::string name, std::string description) {
    p_.name = std::move(name);
    p_.description = std::move(description);
    p_.def.name = p_.name;
  }
  CompositionBuilder& species(std::vector<SpeciesFraction> fractions, std::string source) {
    std::string text;
    for (const auto& f : fractions) text += fmt::format("{}\"{}\": {:g}", text.empty() ? "{" : ", ", f.species, f.mass_fraction);
    p_.def.species = std::move(fractions);
    return record("species", text + "}", std::move(source));
  }
  CompositionBuilder& set(std::string key, float CompositionDef::*field, float v, std::string source) {
    p_.def.*field = v;
    return record(std::move(key), fmt::format("{:g}", v), std::move(source));
  }
  CompositionBuilder& aerosol(const std::string& key, float AerosolDef::*field, float v, std::string source) {
    p_.def.aerosol.*field = v;
    return record("aerosol." + key, fmt::format("{:g}", v), std::move(source));
  }
  CompositionBuilder& evaporates_to(const std::string& species, std::string source) {
    p_.def.aerosol.evaporates_to = species;
    return record("aerosol.evaporates_to", "\"" + species + "\"", std::move(source));
  }
  CompositionBuilder& color(Vec3 c, std::string source) {
    p_.def.color = c;
    return record("color", fmt::format("[{:g}, {:g}, {:g}]", c.x, c.y, c.z), std::move(source));
  }
  // Every key the preset did not set, with the composition default it keeps.
  CompositionPreset done() {
    const CompositionDef& d = p_.def;
    const char* dflt = "the composition default";
    auto unset = [&](const std::string& key, const std::string& value) {
      for (const auto& v : p_.values) {
        if (v.key == key) return;
      }
      p_.values.push_back({key, value, dflt});
    };
    unset("temperature", d.temperature > 0 ? fmt::format("{:g}", d.temperature) : "ambient.temperature");
    unset("cooling_rate", d.cooling_rate >= 0 ? fmt::format("{:g}", d.cooling_rate) : "solver.cooling_rate");
    unset("thermal_diffusivity", fmt::format("{:g}", d.thermal_diffusivity));
    unset("entrainment", fmt::format("{:g}", d.entrainment));
    unset("aerosol.loading", fmt::format("{:g}", d.aerosol.loading));
    unset("aerosol.diameter", fmt::format("{:g}", d.aerosol.diameter));
    unset("aerosol.density", fmt::format("{:g}", d.aerosol.density));
    unset("aerosol.evaporation_rate", fmt::format("{:g}", d.aerosol.evaporation_rate));
    unset("aerosol.evaporates_to", "\"" + d.aerosol.evaporates_to + "\"");
    unset("albedo", fmt::format("{:g}", d.albedo));
    unset("extinction", fmt::format("{:g}", d.extinction));
    unset("lifetime", fmt::format("{:g}", d.lifetime));
    unset("fade_in", fmt::format("{:g}", d.fade_in));
    unset("fade_out", fmt::format("{:g}", d.fade_out));
    return std::move(p_);
  }

 private:
  CompositionBuilder& record(std::string key, std::string value, std::string source) {
    p_.values.push_back({std::move(key), std::move(value), std::move(source)});
    return *this;
  }
  CompositionPreset p_;
};

using C = CompositionDef;
using A = AerosolDef;

// Sources cited below:
//   Hinds, Aerosol Technology, 2nd ed. (1999): particle sizes of common aerosols.
//   Reid et al. (2005), Atmos. Chem. Phys. 5:799: biomass-smoke particle size, density, albedo, extinction.
//   Mulholland (2002), SFPE Handbook 3rd ed., "Smoke production and properties": specific
//     extinction 8.7 m2/g for flaming (soot) smoke, 4.4 m2/g for smouldering smoke.
//   Bond & Bergstrom (2006), Aerosol Sci. Technol. 40:27: soot density 1.8 g/cm3, albedo 0.2-0.3.
//   Bohren & Huffman (1983): droplets much larger than the wavelength extinguish
//     Q_ext = 2 times their cross-section, so the mass extinction is 3 Q_ext / (2 rho_s d).
//   Incropera & DeWitt, Fundamentals of Heat and Mass Transfer: thermal diffusivities at 300 K.
//   McCaffrey (1979), NBSIR 79-1910: fire-plume temperatures.
//   Entrainment coefficients: Morton, Taylor & Turner (1956) for plumes, Fischer
//     et al., Mixing in Inland and Coastal Waters (1979) for jets, Turner (1973)
//     for thermals, Ellison & Turner (1959) for dense currents.
const char* kAirAlpha = "air at 300 K, 22.5e-6 m2/s (Incropera & DeWitt)";
const char* kSmoulderExt = "smouldering smoke, 4.4 m2/g (Mulholland 2002)";
const char* kFlamingExt = "flaming (soot) smoke, 8.7 m2/g (Mulholland 2002)";
const char* kPlumeAlpha = "plumes, top-hat 0.08-0.12 (Morton, Taylor & Turner 1956; physics.md)";
const char* kRadiation = "estimate: radiation only; mixing with the air is the entrainment";

std::vector<CompositionPreset> make_composition_presets() {
  std::vector<CompositionPreset> p;
  p.push_back(CompositionBuilder("smoke", "generic grey smoke: air-like gas, buoyant by temperature alone")
                  .species({{"air", 1}}, "air: buoyancy from temperature alone, a = g (1 - T / T_a)")
                  .color({0.8f, 0.8f, 0.8f}, "light grey, the original prototype's look")
                  .done());
  p.push_back(CompositionBuilder("soot", "dark smoke of a sooty flame")
                  .species({{"air", 1}}, "air-like gas")
                  .aerosol("loading", &A::loading, 1e-4f, "estimate: a lightly sooting flame's plume")
                  .aerosol("diameter", &A::diameter, 0.1e-6f, "soot agglomerates, 0.05-0.5 um (Hinds 1999)")
                  .aerosol("density", &A::density, 1800, "soot material, 1.8 g/cm3 (Bond & Bergstrom 2006)")
                  .color({0.15f, 0.14f, 0.13f}, "near-black: soot albedo is low (about 0.2)")
                  .set("albedo", &C::albedo, 0.25f, "soot, 0.2-0.3 (Bond & Bergstrom 2006)")
                  .set("extinction", &C::extinction, 8700, kFlamingExt)
                  .done());
  p.push_back(
      CompositionBuilder("wood_smoke", "smoke of a wood fire: hot combustion products carrying organic and soot particles")
          .species({{"air", 0.92f}, {"CO2", 0.06f}, {"H2O", 0.02f}},
                   "burnt cellulose (C6H10O5: 1.63 kg CO2, 0.56 kg H2O per kg) diluted about 27-fold by entrained air")
          .set("temperature", &C::temperature, 600, "intermittent-flame region of a fire plume, 300 K above ambient (McCaffrey 1979)")
          .set("cooling_rate", &C::cooling_rate, 0.02f, kRadiation)
          .set("thermal_diffusivity", &C::thermal_diffusivity, 2.2e-5f, kAirAlpha)
          .set("entrainment", &C::entrainment, 0.1f, kPlumeAlpha)
          .aerosol("loading", &A::loading, 5.5e-4f, "soot and tar yield 0.015 kg/kg wood (SFPE Handbook) in 27 kg of gas per kg wood")
          .aerosol("diameter", &A::diameter, 0.25e-6f, "biomass smoke, volume median 0.25-0.3 um (Reid et al. 2005)")
          .aerosol("density", &A::density, 1350, "biomass smoke particles, 1.2-1.5 g/cm3 (Reid et al. 2005)")
          .color({0.55f, 0.55f, 0.58f}, "blue-grey: sub-micron particles scatter blue more")
          .set("albedo", &C::albedo, 0.85f, "fresh biomass smoke, 0.8-0.9 at 550 nm (Reid et al. 2005)")
          .set("extinction", &C::extinction, 4500, "biomass smoke, about 4-5 m2/g (Reid et al. 2005)")
          .set("lifetime", &C::lifetime, 12, "long enough to leave a room-sized domain")
          .set("fade_out", &C::fade_out, 3, "dilution below visibility, at particle resolution")
          .done());
  p.push_back(
      CompositionBuilder("cigarette_smoke", "sidestream tobacco smoke: a thin warm stream of fine blue-grey droplets")
          .species({{"air", 0.97f}, {"CO2", 0.02f}, {"H2O", 0.01f}}, "estimate: combustion products of the burning cone, much diluted")
          .set("temperature", &C::temperature, 330, "estimate: a centimetre above the cone the stream is a few tens of K above ambient")
          .set("cooling_rate", &C::cooling_rate, 0.02f, kRadiation)
          .set("thermal_diffusivity", &C::thermal_diffusivity, 2.2e-5f, kAirAlpha)
          .set("entrainment", &C::entrainment, 0.1f, kPlumeAlpha)
          .aerosol("loading", &A::loading, 1e-3f, "estimate: dense near the source, about 1 g/m3")
          .aerosol("diameter", &A::diameter, 0.25e-6f, "tobacco smoke, 0.01-1 um (Hinds 1999)")
          .aerosol("density", &A::density, 1100, "estimate: liquid tar droplets, near water's density")
          .color({0.7f, 0.74f, 0.82f}, "sidestream smoke looks blue: particles smaller than the wavelength")
          .set("albedo", &C::albedo, 0.95f, "liquid droplets absorb little")
          .set("extinction", &C::extinction, 4400, kSmoulderExt)
          .set("lifetime", &C::lifetime, 20, "the stream stays visible across a room")
          .set("fade_out", &C::fade_out, 5, "dilution below visibility")
          .done());
  p.push_back(CompositionBuilder("candle_soot", "the thin dark soot stream of a candle flame")
                  .species({{"air", 0.95f}, {"CO2", 0.035f}, {"H2O", 0.015f}},
                           "burnt paraffin (C25H52: 3.1 kg CO2, 1.3 kg H2O per kg) diluted about 90-fold")
                  .set("temperature", &C::temperature, 450, "estimate: a few centimetres above the flame tip")
                  .set("cooling_rate", &C::cooling_rate, 0.05f, "estimate: radiation of a sooty stream; mixing with the air is the entrainment")
                  .set("thermal_diffusivity", &C::thermal_diffusivity, 2.2e-5f, kAirAlpha)
                  .set("entrainment", &C::entrainment, 0.1f, kPlumeAlpha)
                  .aerosol("loading", &A::loading, 5e-5f, "estimate: a flickering candle sheds little soot")
                  .aerosol("diameter", &A::diameter, 0.1e-6f, "soot agglomerates, 0.05-0.5 um (Hinds 1999)")
                  .aerosol("density", &A::density, 1800, "soot material, 1.8 g/cm3 (Bond & Bergstrom 2006)")
                  .color({0.12f, 0.11f, 0.1f}, "black soot")
                  .set("albedo", &C::albedo, 0.25f, "soot, 0.2-0.3 (Bond & Bergstrom 2006)")
                  .set("extinction", &C::extinction, 8700, kFlamingExt)
                  .set("lifetime", &C::lifetime, 10, "a candle's stream thins out within a metre")
                  .set("fade_out", &C::fade_out, 3, "dilution below visibility")
                  .done());
  p.push_back(
      CompositionBuilder("dry_ice_fog", "cold CO2 and air with water droplets: heavy, pours over rims and pools")
          .species({{"CO2", 0.5f}, {"air", 0.5f}}, "estimate: sublimated CO2 mixed about 1:1 with the machine's air")
          .set("temperature", &C::temperature, 260, "estimate: CO2 sublimating at 194.7 K (NIST) warmed by the machine's hot water")
          .set("cooling_rate", &C::cooling_rate, 0.05f, "estimate: a cold layer on the floor warms over tens of seconds")
          .set("thermal_diffusivity", &C::thermal_diffusivity, 1.1e-5f, "CO2 at 300 K, 10.9e-6 m2/s (Incropera & DeWitt)")
          .set("entrainment", &C::entrainment, 0.01f, "dense gravity currents entrain far less than plumes (Ellison & Turner 1959)")
          .aerosol("loading", &A::loading, 5e-3f, "estimate: stage fog, about 5 g of liquid water per m3")
          .aerosol("diameter", &A::diameter, 10e-6f, "fog droplets, 5-20 um (Hinds 1999)")
          .aerosol("density", &A::density, 1000, "water")
          .aerosol("evaporation_rate", &A::evaporation_rate, 1.0f, "estimate: 10 um droplets reach saturation within about a second")
          .evaporates_to("H2O", "water: the droplets last while the cold gas is saturated, and go as it warms")
          .color({0.95f, 0.96f, 0.98f}, "white: droplets scatter all wavelengths alike")
          .set("albedo", &C::albedo, 0.99f, "water absorbs almost no visible light (Bohren & Huffman 1983)")
          .set("extinction", &C::extinction, 300, "3 Q_ext / (2 rho_s d), Q_ext = 2, d = 10 um (Bohren & Huffman 1983)")
          .set("lifetime", &C::lifetime, 30, "a fog layer lingers")
          .set("fade_out", &C::fade_out, 5, "the last droplets evaporate")
          .done());
  p.push_back(CompositionBuilder("steam", "water vapour from boiling water: invisible at the spout, condensing into a white plume as it meets cool air, then evaporating")
                  .species({{"H2O", 0.6f}, {"air", 0.4f}}, "estimate: at the spout, vapour mixed with some entrained air")
                  .set("temperature", &C::temperature, 373.15f, "water boils at 373.15 K at 101325 Pa")
                  .set("cooling_rate", &C::cooling_rate, 0.02f, kRadiation)
                  .set("thermal_diffusivity", &C::thermal_diffusivity, 2.0e-5f, "water vapour at 380 K, 20.4e-6 m2/s (Incropera & DeWitt)")
                  .set("entrainment", &C::entrainment, 0.08f, "round jets, top-hat 0.076 (Fischer et al. 1979)")
                  .aerosol("loading", &A::loading, 0.0f, "none at the spout: the vapour is unsaturated at 373 K")
                  .aerosol("diameter", &A::diameter, 5e-6f, "estimate: fresh condensation droplets, a few um (Hinds 1999)")
                  .aerosol("density", &A::density, 1000, "water")
                  .aerosol("evaporation_rate", &A::evaporation_rate, 5.0f, "estimate: micron droplets reach saturation within a fraction of a second")
                  .evaporates_to("H2O", "water: condenses above saturation, evaporates below")
                  .color({1.0f, 1.0f, 1.0f}, "white")
                  .set("albedo", &C::albedo, 0.99f, "water absorbs almost no visible light (Bohren & Huffman 1983)")
                  .set("extinction", &C::extinction, 600, "3 Q_ext / (2 rho_s d), Q_ext = 2, d = 5 um (Bohren & Huffman 1983)")
                  .set("lifetime", &C::lifetime, 6, "steam is gone within seconds")
                  .set("fade_out", &C::fade_out, 1, "the last of the plume")
                  .done());
  p.push_back(
      CompositionBuilder("glycol_fog", "theatrical fog: glycol-water droplets near room temperature, hovering")
          .species({{"air", 0.99f}, {"propylene_glycol", 0.005f}, {"H2O", 0.005f}},
                   "estimate: fog fluid vapour, mostly air by the time the fog leaves the nozzle")
          .set("temperature", &C::temperature, 298, "estimate: the heated fluid cools to near room temperature within a metre")
          .set("cooling_rate", &C::cooling_rate, 0.02f, kRadiation)
          .set("thermal_diffusivity", &C::thermal_diffusivity, 2.2e-5f, kAirAlpha)
          .set("entrainment", &C::entrainment, 0.05f, "estimate: a slow, weakly buoyant fog")
          .aerosol("loading", &A::loading, 2e-3f, "estimate: a dense stage effect")
          .aerosol("diameter", &A::diameter, 1.5e-6f, "estimate: fog-fluid droplets, about 0.5-2 um")
          .aerosol("density", &A::density, 1036, "propylene glycol, 1.036 g/cm3 (NIST)")
          .aerosol("evaporation_rate", &A::evaporation_rate, 0.01f, "estimate: glycol droplets last minutes")
          .evaporates_to("propylene_glycol", "the droplets are mostly glycol")
          .color({0.92f, 0.93f, 0.95f}, "white")
          .set("albedo", &C::albedo, 0.99f, "glycol absorbs almost no visible light")
          .set("extinction", &C::extinction, 1930, "3 Q_ext / (2 rho_s d), Q_ext = 2, d = 1.5 um (Bohren & Huffman 1983)")
          .set("lifetime", &C::lifetime, 60, "a fog effect lasts a minute or more")
          .set("fade_out", &C::fade_out, 10, "slow evaporation")
          .done());
  p.push_back(CompositionBuilder("incense", "smouldering incense: a thin, wavering blue-grey stream")
                  .species({{"air", 0.98f}, {"CO2", 0.015f}, {"H2O", 0.005f}}, "estimate: smouldering products, much diluted")
                  .set("temperature", &C::temperature, 320, "estimate: the stream a centimetre above the glowing tip")
                  .set("cooling_rate", &C::cooling_rate, 0.02f, kRadiation)
                  .set("thermal_diffusivity", &C::thermal_diffusivity, 2.2e-5f, kAirAlpha)
                  .set("entrainment", &C::entrainment, 0.1f, kPlumeAlpha)
                  .aerosol("loading", &A::loading, 5e-4f, "estimate")
                  .aerosol("diameter", &A::diameter, 0.15e-6f, "smouldering smoke, 0.1-1 um (Hinds 1999)")
                  .aerosol("density", &A::density, 1200, "estimate: organic droplets")
                  .color({0.72f, 0.74f, 0.8f}, "blue-grey: particles smaller than the wavelength")
                  .set("albedo", &C::albedo, 0.93f, "organic droplets absorb little")
                  .set("extinction", &C::extinction, 4400, kSmoulderExt)
                  .set("lifetime", &C::lifetime, 20, "the stream stays visible across a room")
                  .set("fade_out", &C::fade_out, 5, "dilution below visibility")
                  .done());
  p.push_back(
      CompositionBuilder("mushroom_burst", "a hot one-shot burst of combustion gas and dust: rises as a thermal and rolls into a vortex ring (use it with a burst emitter)")
          .species({{"air", 0.8f}, {"CO2", 0.12f}, {"H2O", 0.08f}}, "estimate: hydrocarbon combustion products diluted about 1:4")
          .set("temperature", &C::temperature, 1200, "estimate: a fireball's gas after its flame phase, 1000-1500 K")
          .set("cooling_rate", &C::cooling_rate, 0.1f, "estimate: a hot sooty fireball radiates; mixing with the air is the entrainment")
          .set("thermal_diffusivity", &C::thermal_diffusivity, 2.2e-5f, kAirAlpha)
          .set("entrainment", &C::entrainment, 0.25f, "thermals spread at about r = 0.25 z (Turner 1973, Buoyancy Effects in Fluids)")
          .aerosol("loading", &A::loading, 5e-3f, "estimate: dust and soot lifted by the burst")
          .aerosol("diameter", &A::diameter, 2e-6f, "estimate: fine dust and ash")
          .aerosol("density", &A::density, 2000, "mineral dust and ash, about 2 g/cm3")
          .color({0.45f, 0.38f, 0.32f}, "brown-grey dust")
          .set("albedo", &C::albedo, 0.6f, "estimate: dust mixed with soot")
          .set("extinction", &C::extinction, 750, "3 Q_ext / (2 rho_s d), Q_ext = 2, d = 2 um (Bohren & Huffman 1983)")
          .set("lifetime", &C::lifetime, 20, "the cloud rises for tens of seconds")
          .set("fade_out", &C::fade_out, 4, "dilution below visibility")
          .done());
  return p;
}

}  // namespace

const std::vector<CompositionPreset>& composition_presets() {
  static const std::vector<CompositionPreset> presets = make_composition_presets();
  return presets;
}

namespace {

// Builds a material preset the way compositions are built: each value set
// with where it comes from, so `wisp presets` can show both.
class MaterialBuilder {
 public:
  MaterialBuilder(std::string name, std::string description) {
    p_.name = std::move(name);
    p_.description = std::move(description);
    p_.material = MaterialDef{};
    p_.material.name = p_.name;
    p_.material.friction = 0;
  }
  MaterialBuilder& set(const char* key, float MaterialDef::*field, float value, const char* source) {
    p_.material.*field = value;
    p_.values.push_back({key, fmt::format("{:g}", value), source});
    return *this;
  }
  MaterialPreset done() { return std::move(p_); }

 private:
  MaterialPreset p_;
};

using M = MaterialDef;
// Natural-convection coefficients in still air are 2-25 W/(m^2 K)
// (Incropera & DeWitt, Fundamentals of Heat and Mass Transfer, table 1.1).
constexpr const char* kConvection = "natural convection in air, 2-25 W/(m2 K) (Incropera & DeWitt, table 1.1)";
constexpr const char* kSlip = "gas slides on a smooth surface";
constexpr const char* kNoBounce = "gas does not bounce";

std::vector<MaterialPreset> make_material_presets() {
  std::vector<MaterialPreset> v;
  v.push_back(MaterialBuilder("smooth", "any smooth surface: smoke slides along it")
                  .set("friction", &M::friction, 0, kSlip).set("restitution", &M::restitution, 0, kNoBounce).done());
  v.push_back(MaterialBuilder("default", "painted or plastic surface")
                  .set("friction", &M::friction, 0.3f, "partial slip").set("restitution", &M::restitution, 0, kNoBounce)
                  .done());
  v.push_back(MaterialBuilder("rough", "rough concrete or brick: smoke is held back")
                  .set("friction", &M::friction, 1.0f, "near no-slip on impact")
                  .set("roughness", &M::roughness, 1.0f, "no-slip in the contact layer")
                  .set("restitution", &M::restitution, 0, kNoBounce).done());
  v.push_back(MaterialBuilder("glass", "smooth glass at room temperature")
                  .set("friction", &M::friction, 0.0f, kSlip).set("roughness", &M::roughness, 0.0f, kSlip)
                  .set("heat_transfer", &M::heat_transfer, 5.0f, kConvection).done());
  v.push_back(MaterialBuilder("polished_steel", "polished stainless steel: slippery, conducts heat")
                  .set("friction", &M::friction, 0.05f, "near slip").set("roughness", &M::roughness, 0.05f, "Ra < 0.1 um")
                  .set("heat_transfer", &M::heat_transfer, 10.0f, kConvection).done());
  v.push_back(MaterialBuilder("wood", "planed wood: slightly rough, insulating")
                  .set("friction", &M::friction, 0.4f, "partial slip").set("roughness", &M::roughness, 0.4f, "grain")
                  .set("heat_transfer", &M::heat_transfer, 2.0f, "low end of natural convection: wood insulates")
                  .set("deposition", &M::deposition, 0.05f, "porous surface keeps some soot").done());
  v.push_back(MaterialBuilder("concrete", "rough concrete: no-slip")
                  .set("friction", &M::friction, 1.0f, "no-slip on impact").set("roughness", &M::roughness, 1.0f, "no-slip")
                  .set("heat_transfer", &M::heat_transfer, 5.0f, kConvection)
                  .set("deposition", &M::deposition, 0.1f, "rough, porous surface keeps soot").done());
  v.push_back(MaterialBuilder("fabric_mesh", "a woven screen: half the smoke passes, slowed")
                  .set("friction", &M::friction, 0.5f, "fibres").set("roughness", &M::roughness, 0.6f, "fibres")
                  .set("porosity", &M::porosity, 0.5f, "open area of a loose weave")
                  .set("pressure_loss", &M::pressure_loss, 0.4f, "screen loss coefficient about 1 (speed kept sqrt(1/(1+K)) ~ 0.6)")
                  .set("deposition", &M::deposition, 0.1f, "fibres catch droplets")
                  .set("filtering", &M::filtering, 0.05f, "a coarse weave stops few sub-micron particles").done());
  v.push_back(MaterialBuilder("ice", "ice at -10 C: cools what touches it, wet droplets stick")
                  .set("friction", &M::friction, 0.02f, kSlip).set("temperature", &M::temperature, 263.15f, "-10 C")
                  .set("heat_transfer", &M::heat_transfer, 15.0f, kConvection)
                  .set("deposition", &M::deposition, 0.3f, "droplets freeze onto it").done());
  v.push_back(MaterialBuilder("hot_plate", "a cooking plate at 300 C: drives a plume")
                  .set("friction", &M::friction, 0.1f, "smooth metal").set("temperature", &M::temperature, 573.15f, "300 C")
                  .set("heat_transfer", &M::heat_transfer, 25.0f, kConvection).done());
  v.push_back(MaterialBuilder("charcoal_filter", "activated charcoal: most smoke passes, most aerosol stays")
                  .set("friction", &M::friction, 0.8f, "granular").set("roughness", &M::roughness, 0.8f, "granular")
                  .set("porosity", &M::porosity, 0.8f, "open, granular bed")
                  .set("pressure_loss", &M::pressure_loss, 0.5f, "bed resistance")
                  .set("filtering", &M::filtering, 0.9f, "adsorbs 90% of the aerosol passing")
                  .set("deposition", &M::deposition, 0.5f, "adsorbs on contact").done());
  return v;
}

}  // namespace

const std::vector<MaterialPreset>& material_presets() {
  static const std::vector<MaterialPreset> presets = make_material_presets();
  return presets;
}

const CompositionPreset* find_composition_preset(std::string_view name) {
  for (const auto& p : composition_presets()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const MaterialPreset* find_material_preset(std::string_view name) {
  for (const auto& p : material_presets()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace wisp
