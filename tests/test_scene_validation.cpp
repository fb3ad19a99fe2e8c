// The scene loader's promise: every wrong value is an Error of kind
// invalid_input whose `where` names the exact JSON pointer (or file:line:col,
// or the path) and whose message says what was expected; unknown keys get a
// "did you mean"; a valid scene survives scene_to_json() and back unchanged.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "support.h"
#include "wisp/scene_load.h"

namespace wisp {
namespace {

using Json = nlohmann::ordered_json;

// A valid scene that uses every key the format has, each with a value other
// than its default, so that a round trip that drops or resets a key shows.
const std::string kEveryKey = test::read_text(test::source_path("tests/scenes/every_key.json"));

// kEveryKey with the value at `pointer` replaced (or added), as scene text.
std::string every_key_with(const std::string& pointer, const Json& value) {
  Json j = Json::parse(kEveryKey);
  j[Json::json_pointer(pointer)] = value;
  return j.dump();
}

Error error_of(const std::string& text) { return test::rejection_of(text); }

// ---------------------------------------------------------------------------
// One rejected value per case: the scene is kEveryKey with one value changed,
// so the error can only come from that value.

struct BadValue {
  const char* name;       // test name
  const char* pointer;    // what to change in kEveryKey
  const char* value;      // JSON text of the new value
  const char* where;      // the pointer the error must name
  const char* expected;   // a part of the message: what was expected
};

std::ostream& operator<<(std::ostream& os, const BadValue& c) { return os << c.name; }

class RejectsBadValue : public ::testing::TestWithParam<BadValue> {};

TEST_P(RejectsBadValue, NamesThePointerAndWhatWasExpected) {
  const BadValue& c = GetParam();
  const Error e = error_of(every_key_with(c.pointer, Json::parse(c.value)));
  EXPECT_EQ(e.kind, Error::Kind::invalid_input);
  EXPECT_EQ(e.where, std::string("<string>: ") + c.where);
  EXPECT_NE(e.message.find(c.expected), std::string::npos)
      << "message: " << e.message << "\nexpected it to contain: " << c.expected;
}

const BadValue kBadValues[] = {
    // Top level.
    {"NameWrongType", "/name", "5", "/name", "expected a string, got 5"},
    {"NameEmpty", "/name", R"("")", "/name", "expected a non-empty name"},
    {"TopLevelUnknownKey", "/emiters", "[]", "/emiters", R"(unknown key "emiters" (did you mean "emitters"?))"},

    // domain
    {"DomainWrongType", "/domain", "3", "/domain", "expected an object, got 3"},
    {"DomainMinWrongType", "/domain/min", R"("low")", "/domain/min",
     R"(expected an array of 3 numbers [x, y, z], got the string "low")"},
    {"DomainMinTooShort", "/domain/min", "[0, 0]", "/domain/min",
     "expected an array of 3 numbers [x, y, z], got an array of 2"},
    {"DomainMaxComponentWrongType", "/domain/max/1", R"("2")", "/domain/max/1",
     R"(expected a finite number, got the string "2")"},
    {"DomainMaxNotAboveMin", "/domain/max", "[1, 0, 1]", "/domain/max",
     "expected max > min on every axis; axis y has min 0, max 0"},
    {"DomainMaxBelowMin", "/domain/max", "[-2, 2, 1]", "/domain/max", "axis x has min -1, max -2"},
    {"DomainBoundaryMisspelt", "/domain/boundary", R"("clsoed")", "/domain/boundary",
     R"(expected one of "open", "closed", got "clsoed" (did you mean "closed"?))"},
    {"DomainBoundaryWrongType", "/domain/boundary", "true", "/domain/boundary",
     R"(expected one of "open", "closed", got true)"},
    {"DomainFrictionNegative", "/domain/friction", "-0.1", "/domain/friction", "expected a number >= 0, got -0.1"},
    {"DomainRestitutionAboveOne", "/domain/restitution", "1.5", "/domain/restitution",
     "expected a number >= 0 and <= 1, got 1.5"},
    {"DomainUnknownKey", "/domain/boundry", R"("open")", "/domain/boundry",
     R"(unknown key "boundry" (did you mean "boundary"?))"},

    // ambient
    {"AmbientWrongType", "/ambient", "[]", "/ambient", "expected an object, got an array"},
    {"AmbientTemperatureZero", "/ambient/temperature", "0", "/ambient/temperature", "expected a number > 0, got 0"},
    {"AmbientTemperatureWrongType", "/ambient/temperature", R"("warm")", "/ambient/temperature",
     R"(expected a number > 0, got the string "warm")"},
    {"AmbientGravityNull", "/ambient/gravity/1", "null", "/ambient/gravity/1", "expected a finite number, got null"},
    {"AmbientWindWrongType", "/ambient/wind", "1", "/ambient/wind", "expected an array of 3 numbers [x, y, z], got 1"},
    {"AmbientUnknownKey", "/ambient/wnd", "[1, 0, 0]", "/ambient/wnd", R"(unknown key "wnd" (did you mean "wind"?))"},

    // solver
    {"SolverWrongType", "/solver", "[]", "/solver", "expected an object, got an array"},
    {"SpacingZero", "/solver/particle_spacing", "0", "/solver/particle_spacing", "expected a number > 0, got 0"},
    {"SpacingWrongType", "/solver/particle_spacing", R"("0.05")", "/solver/particle_spacing",
     R"(expected a number > 0, got the string "0.05")"},
    {"SmoothingRatioTooLarge", "/solver/smoothing_ratio", "5", "/solver/smoothing_ratio",
     "expected a number >= 0.5 and <= 4, got 5"},
    {"SmoothingRatioTooSmall", "/solver/smoothing_ratio", "0.25", "/solver/smoothing_ratio",
     "expected a number >= 0.5 and <= 4, got 0.25"},
    {"RestDensityNegative", "/solver/rest_density", "-1", "/solver/rest_density", "expected a number > 0, got -1"},
    {"StiffnessZero", "/solver/stiffness", "0", "/solver/stiffness", "expected a number > 0, got 0"},
    {"ClampPressureWrongType", "/solver/clamp_pressure", "1", "/solver/clamp_pressure",
     "expected true or false, got 1"},
    {"ViscosityNegative", "/solver/viscosity", "-0.01", "/solver/viscosity", "expected a number >= 0, got -0.01"},
    {"ThermalDiffusivityNegative", "/solver/thermal_diffusivity", "-1", "/solver/thermal_diffusivity",
     "expected a number >= 0, got -1"},
    {"CoolingRateNegative", "/solver/cooling_rate", "-1", "/solver/cooling_rate", "expected a number >= 0, got -1"},
    {"DragNegative", "/solver/drag", "-1", "/solver/drag", "expected a number >= 0, got -1"},
    {"VorticityNegative", "/solver/vorticity_confinement", "-1", "/solver/vorticity_confinement",
     "expected a number >= 0, got -1"},
    {"DampingNegative", "/solver/damping", "-1", "/solver/damping", "expected a number >= 0, got -1"},
    {"BuoyancyScaleWrongType", "/solver/buoyancy_scale", R"({"x": 1})", "/solver/buoyancy_scale",
     "expected a finite number, got an object"},
    {"MaxSpeedZero", "/solver/max_speed", "0", "/solver/max_speed", "expected a number > 0, got 0"},
    {"NeighboursMisspelt", "/solver/neighbours", R"("cell_avrage")", "/solver/neighbours",
     R"(expected one of "exact", "cell_average", got "cell_avrage" (did you mean "cell_average"?))"},
    {"NeighboursWrongType", "/solver/neighbours", "2", "/solver/neighbours",
     R"(expected one of "exact", "cell_average", got 2)"},
    {"SolverUnknownKey", "/solver/viscosty", "0.1", "/solver/viscosty",
     R"(unknown key "viscosty" (did you mean "viscosity"?))"},

    // solver.turbulence
    {"TurbulenceWrongType", "/solver/turbulence", "1", "/solver/turbulence", "expected an object, got 1"},
    {"TurbulenceAmplitudeNegative", "/solver/turbulence/amplitude", "-1", "/solver/turbulence/amplitude",
     "expected a number >= 0, got -1"},
    {"TurbulenceScaleZero", "/solver/turbulence/scale", "0", "/solver/turbulence/scale",
     "expected a number > 0, got 0"},
    {"TurbulenceFrequencyWrongType", "/solver/turbulence/frequency", "false", "/solver/turbulence/frequency",
     "expected a number >= 0, got false"},
    {"TurbulenceSeedFractional", "/solver/turbulence/seed", "1.5", "/solver/turbulence/seed",
     "expected a whole number, got 1.5"},
    {"TurbulenceSeedNegative", "/solver/turbulence/seed", "-1", "/solver/turbulence/seed",
     "expected a number >= 0 and <= 4.29497e+09, got -1"},
    {"TurbulenceSeedAbove32Bits", "/solver/turbulence/seed", "4294967296", "/solver/turbulence/seed",
     "expected a number >= 0 and <= 4.29497e+09, got 4294967296"},
    {"TurbulenceUnknownKey", "/solver/turbulence/frequncy", "1", "/solver/turbulence/frequncy",
     R"(unknown key "frequncy" (did you mean "frequency"?))"},

    // solver.time_step
    {"PressureSolverMisspelt", "/solver/pressure_solver", R"("dfsp")", "/solver/pressure_solver",
     R"(expected one of "wcsph", "dfsph", got "dfsp" (did you mean "dfsph"?))"},
    {"DfsphDensityErrorTooLarge", "/solver/dfsph/max_density_error", "0.6", "/solver/dfsph/max_density_error",
     "got 0.6"},
    {"DfsphIterationsZero", "/solver/dfsph/max_iterations", "0", "/solver/dfsph/max_iterations", "got 0"},
    {"DfsphUnknownKey", "/solver/dfsph/max_iters", "5", "/solver/dfsph/max_iters",
     R"(unknown key "max_iters"; known keys here: max_density_error, max_divergence_error, max_iterations)"},
    {"TimeStepWrongType", "/solver/time_step", R"("adaptive")", "/solver/time_step",
     R"(expected an object, got the string "adaptive")"},
    {"TimeStepFixedAndMax", "/solver/time_step", R"({"fixed": 0.001, "max": 0.002})", "/solver/time_step/max",
     R"(a time step is either {"fixed": s} or {"max": s, "cfl": c}, not both)"},
    {"TimeStepFixedAndCfl", "/solver/time_step", R"({"fixed": 0.001, "cfl": 0.5})", "/solver/time_step/cfl",
     "not both"},
    {"TimeStepFixedZero", "/solver/time_step", R"({"fixed": 0})", "/solver/time_step/fixed",
     "expected a number > 0, got 0"},
    {"TimeStepMaxNegative", "/solver/time_step/max", "-0.001", "/solver/time_step/max",
     "expected a number > 0, got -0.001"},
    {"TimeStepCflAboveOne", "/solver/time_step/cfl", "1.5", "/solver/time_step/cfl",
     "expected a number > 0 and <= 1, got 1.5"},
    {"TimeStepCflZero", "/solver/time_step/cfl", "0", "/solver/time_step/cfl",
     "expected a number > 0 and <= 1, got 0"},
    {"TimeStepUnknownKey", "/solver/time_step/maxx", "0.1", "/solver/time_step/maxx",
     R"(unknown key "maxx" (did you mean "max"?))"},
    // In fixed mode "max" is not a key at all, so an unrelated key lists the one there is.
    {"TimeStepFixedUnknownKey", "/solver/time_step", R"({"fixed": 0.001, "adaptive": false})",
     "/solver/time_step/adaptive", R"(unknown key "adaptive"; known keys here: fixed)"},
    // 1/24 s is one frame at the scene's 24 fps.
    {"FixedStepLongerThanAFrame", "/solver/time_step", R"({"fixed": 0.05})", "/solver/time_step/fixed",
     "0.05 s is longer than one output frame (1/fps = 0.0416667 s)"},

    // compositions
    {"CompositionsWrongType", "/compositions", R"(["smoke"])", "/compositions",
     "expected an object of named compositions, e.g. {\"smoke\": {}}, got an array"},
    {"CompositionsEmpty", "/compositions", "{}", "/compositions",
     "expected an object of named compositions, e.g. {\"smoke\": {}}, got an empty object"},
    {"CompositionWrongType", "/compositions/smoke", R"("grey")", "/compositions/smoke",
     R"(expected an object, got the string "grey")"},
    {"CompositionColorAboveOne", "/compositions/smoke/color", "[1.2, 0, 0]", "/compositions/smoke/color/0",
     "expected a number >= 0 and <= 1, got 1.2"},
    {"CompositionColorNegative", "/compositions/tinted/color/2", "-0.5", "/compositions/tinted/color/2",
     "expected a number >= 0 and <= 1, got -0.5"},
    {"CompositionPresetMisspelt", "/compositions/dark/preset", R"("sooot")", "/compositions/dark/preset",
     R"(expected one of "smoke", "soot", "wood_smoke", "cigarette_smoke", "candle_soot", "dry_ice_fog", "steam", "glycol_fog", "incense", "mushroom_burst", got "sooot" (did you mean "soot"?))"},
    {"CompositionPresetWrongType", "/compositions/dark/preset", "1", "/compositions/dark/preset",
     R"(expected one of "smoke", "soot", "wood_smoke", "cigarette_smoke", "candle_soot", "dry_ice_fog", "steam", "glycol_fog", "incense", "mushroom_burst", got 1)"},
    {"CompositionUnknownKey", "/compositions/smoke/colour", "[0, 0, 0]", "/compositions/smoke/colour",
     R"(unknown key "colour" (did you mean "color"?))"},
    // A name with '/' is escaped as ~1 in the pointer.
    {"CompositionNameEscapedInPointer", "/compositions/a~1b", R"({"colr": [0, 0, 0]})",
     "/compositions/a~1b/colr", R"(unknown key "colr" (did you mean "color"?))"},

    // emitters
    {"EmittersWrongType", "/emitters", "{}", "/emitters", "expected an array of emitters, got an object"},
    {"EmitterWrongType", "/emitters/1", "5", "/emitters/1", "expected an object, got 5"},
    {"EmitterRateNegative", "/emitters/0/rate", "-5", "/emitters/0/rate", "expected a number >= 0 and <= 1e+09, got -5"},
    {"EmitterRateHuge", "/emitters/0/rate", "1e30", "/emitters/0/rate", "expected a number >= 0 and <= 1e+09, got 1e+30"},
    {"BurstTooLarge", "/emitters/1/shape/size", "[100, 100, 100]", "/emitters/1/shape", "more than a scene may hold (2^31)"},
    {"EmitterRateWrongType", "/emitters/0/rate", R"("fast")", "/emitters/0/rate",
     R"(expected a number >= 0 and <= 1e+09, got the string "fast")"},
    {"EmitterCompositionUnknown", "/emitters/0/composition", R"("dakr")", "/emitters/0/composition",
     R"(expected one of "smoke", "dark", "tinted", "fog", "custom", got "dakr" (did you mean "dark"?))"},
    {"EmitterCompositionUnrelated", "/emitters/3/composition", R"("fire")", "/emitters/3/composition",
     R"(expected one of "smoke", "dark", "tinted", "fog", "custom", got "fire")"},
    {"EmitterModeMisspelt", "/emitters/0/mode", R"("bursts")", "/emitters/0/mode",
     R"(expected one of "continuous", "burst", got "bursts" (did you mean "burst"?))"},
    {"EmitterVelocityTooShort", "/emitters/0/velocity", "[0, 1]", "/emitters/0/velocity",
     "expected an array of 3 numbers [x, y, z], got an array of 2"},
    {"EmitterVelocityComponentWrongType", "/emitters/0/velocity/2", "[]", "/emitters/0/velocity/2",
     "expected a finite number, got an array"},
    {"EmitterVelocityJitterNegative", "/emitters/0/velocity_jitter", "-1", "/emitters/0/velocity_jitter",
     "expected a number >= 0, got -1"},
    {"EmitterPositionJitterNegative", "/emitters/0/position_jitter", "-0.1", "/emitters/0/position_jitter",
     "expected a number >= 0, got -0.1"},
    {"EmitterTemperatureZero", "/emitters/0/temperature", "0", "/emitters/0/temperature",
     "expected a number > 0, got 0"},
    {"EmitterLifetimeZero", "/emitters/0/lifetime", "0", "/emitters/0/lifetime", "expected a number > 0, got 0"},
    {"EmitterStartNegative", "/emitters/0/start", "-1", "/emitters/0/start", "expected a number >= 0, got -1"},
    {"EmitterStopBeforeStart", "/emitters/0/stop", "0.2", "/emitters/0/stop", "expected a number >= 0.5, got 0.2"},
    {"EmitterStopWrongType", "/emitters/0/stop", R"("never")", "/emitters/0/stop",
     R"(expected a number >= 0.5, got the string "never")"},
    {"EmitterSeedFractional", "/emitters/0/seed", "0.5", "/emitters/0/seed", "expected a whole number, got 0.5"},
    {"EmitterSeedNegative", "/emitters/0/seed", "-3", "/emitters/0/seed", "expected a number >= 0 and <= 9e+15"},
    {"EmitterUnknownKey", "/emitters/2/rat", "10", "/emitters/2/rat", R"(unknown key "rat" (did you mean "rate"?))"},

    // emitters[].shape
    {"EmitterShapeWrongType", "/emitters/0/shape", R"("disc")", "/emitters/0/shape",
     R"(expected an object, got the string "disc")"},
    {"EmitterShapeTypeMissing", "/emitters/0/shape", R"({"center": [0, 0, 0]})", "/emitters/0/shape/type",
     R"(missing; expected one of "point", "sphere", "disc", "box")"},
    {"EmitterShapePlaneIsForColliders", "/emitters/0/shape/type", R"("plane")", "/emitters/0/shape/type",
     R"(expected one of "point", "sphere", "disc", "box", got "plane")"},
    {"EmitterShapeTypeWrongType", "/emitters/0/shape/type", "1", "/emitters/0/shape/type",
     R"(expected one of "point", "sphere", "disc", "box", got 1)"},
    {"EmitterShapeRadiusZero", "/emitters/0/shape/radius", "0", "/emitters/0/shape/radius",
     "expected a number > 0, got 0"},
    {"EmitterShapeZeroNormal", "/emitters/0/shape/normal", "[0, 0, 0]", "/emitters/0/shape/normal",
     "expected a non-zero direction [x, y, z]"},
    {"EmitterShapeCenterComponentWrongType", "/emitters/3/shape/center/1", R"("a")", "/emitters/3/shape/center/1",
     R"(expected a finite number, got the string "a")"},
    {"EmitterBoxSizeZero", "/emitters/1/shape/size/1", "0", "/emitters/1/shape/size/1",
     "expected a number > 0, got 0"},
    // Which keys a shape has depends on its type: a box has no radius.
    {"EmitterBoxHasNoRadius", "/emitters/1/shape/radius", "0.1", "/emitters/1/shape/radius",
     R"(unknown key "radius"; known keys here: type, center, size)"},
    {"EmitterShapeUnknownKey", "/emitters/0/shape/centre", "[0, 0, 0]", "/emitters/0/shape/centre",
     R"(unknown key "centre" (did you mean "center"?))"},

    // colliders
    {"CollidersWrongType", "/colliders", "1", "/colliders", "expected an array of colliders, got 1"},
    {"ColliderWrongType", "/colliders/0", "null", "/colliders/0", "expected an object, got null"},
    {"ColliderShapeMissing", "/colliders/2", R"({"friction": 0.1})", "/colliders/2/shape",
     R"(missing; expected a shape such as {"type": "box")"},
    {"ColliderShapeDiscIsForEmitters", "/colliders/0/shape/type", R"("disc")", "/colliders/0/shape/type",
     R"(expected one of "plane", "box", "sphere", "cylinder", "capsule", "cone", "torus", "mesh", "union", "intersection", "difference", "shell", got "disc")"},
    {"ColliderShapeTypeMisspelt", "/colliders/0/shape/type", R"("plnae")", "/colliders/0/shape/type",
     R"((did you mean "plane"?))"},
    {"ColliderPlaneZeroNormal", "/colliders/0/shape/normal", "[0, 0, 0]", "/colliders/0/shape/normal",
     "expected a non-zero direction [x, y, z]"},
    {"ColliderPlaneHasPointNotCenter", "/colliders/0/shape/center", "[0, 0, 0]", "/colliders/0/shape/center",
     R"(unknown key "center"; known keys here: type, point, rotation, scale, normal)"},
    {"ColliderSphereRadiusNegative", "/colliders/2/shape/radius", "-1", "/colliders/2/shape/radius",
     "expected a number > 0, got -1"},
    {"ColliderBoxSizeWrongType", "/colliders/1/shape/size", "0.5", "/colliders/1/shape/size",
     "expected an array of 3 numbers [x, y, z], got 0.5"},
    {"ColliderShapeUnknownKey", "/colliders/2/shape/raduis", "0.1", "/colliders/2/shape/raduis",
     R"(unknown key "raduis" (did you mean "radius"?))"},
    {"ColliderMaterialMisspelt", "/colliders/0/material", R"("rogh")", "/colliders/0/material",
     R"(expected one of "smooth", "default", "rough", "glass", "polished_steel", "wood", "concrete", "fabric_mesh", "ice", "hot_plate", "charcoal_filter", got "rogh" (did you mean "rough"?))"},
    {"ColliderMaterialWrongType", "/colliders/0/material", "true", "/colliders/0/material",
     R"(expected one of "smooth", "default", "rough", "glass", "polished_steel", "wood", "concrete", "fabric_mesh", "ice", "hot_plate", "charcoal_filter", got true)"},
    {"ColliderFrictionNegative", "/colliders/1/friction", "-1", "/colliders/1/friction",
     "expected a number >= 0, got -1"},
    {"ColliderRestitutionAboveOne", "/colliders/1/restitution", "2", "/colliders/1/restitution",
     "expected a number >= 0 and <= 1, got 2"},
    {"ColliderUnknownKey", "/colliders/1/frction", "0.1", "/colliders/1/frction",
     R"(unknown key "frction" (did you mean "friction"?))"},

    // output
    {"OutputWrongType", "/output", "true", "/output", "expected an object, got true"},
    {"OutputFpsZero", "/output/fps", "0", "/output/fps", "expected a number > 0, got 0"},
    {"OutputFpsWrongType", "/output/fps", R"("30")", "/output/fps", R"(expected a number > 0, got the string "30")"},
    {"OutputFramesNegative", "/output/frames", "-1", "/output/frames", "expected a number >= 0 and <= 1e+07, got -1"},
    {"OutputFramesFractional", "/output/frames", "2.5", "/output/frames", "expected a whole number, got 2.5"},
    {"OutputPreviewEveryNegative", "/output/preview_every", "-1", "/output/preview_every",
     "expected a number >= 0 and <= 1e+07, got -1"},
    {"OutputPreviewEveryHuge", "/output/preview_every", "4294967297", "/output/preview_every",
     "expected a number >= 0 and <= 1e+07, got 4294967297"},
    {"DragBeyondFloat", "/solver/drag", "1e39", "/solver/drag",
     "expected a number >= 0 within single precision (magnitude below 3.4e38), got 1e+39"},
    {"GravityBeyondFloat", "/ambient/gravity", "[0, -1e39, 0]", "/ambient/gravity/1",
     "within single precision"},
    {"PreviewSizeOneNumber", "/output/preview_size", "[320]", "/output/preview_size",
     "expected [width, height] in pixels, got an array"},
    {"PreviewSizeWrongType", "/output/preview_size", R"("320x240")", "/output/preview_size",
     R"(expected [width, height] in pixels, got the string "320x240")"},
    {"PreviewWidthTooSmall", "/output/preview_size/0", "8", "/output/preview_size/0",
     "expected a number >= 16 and <= 8192, got 8"},
    {"PreviewHeightTooLarge", "/output/preview_size/1", "10000", "/output/preview_size/1",
     "expected a number >= 16 and <= 8192, got 10000"},
    {"PreviewHeightWrongType", "/output/preview_size/1", "null", "/output/preview_size/1",
     "expected a number >= 16 and <= 8192, got null"},
    {"PreviewWidthFractional", "/output/preview_size/0", "320.5", "/output/preview_size/0",
     "expected a whole number of pixels, got 320.5"},
    {"OutputUnknownKey", "/output/frame", "3", "/output/frame", R"(unknown key "frame" (did you mean "frames"?))"},

    // Across sections: the smallest side of the domain is 2 m.
    {"SpacingTooCoarseForDomain", "/solver/particle_spacing", "1.5", "/solver/particle_spacing",
     "1.5 m is too coarse for a domain whose smallest side is 2 m; expected at most half of it"},
};

INSTANTIATE_TEST_SUITE_P(SceneValidation, RejectsBadValue, ::testing::ValuesIn(kBadValues),
                         [](const ::testing::TestParamInfo<BadValue>& i) { return std::string(i.param.name); });

// The same rules through the command line: each is exit code 2 and one line on
// stderr that begins "wisp: error:" and names the file and the pointer.
class CliRejectsBadValue : public ::testing::TestWithParam<BadValue> {};

TEST_P(CliRejectsBadValue, ExitsTwoWithOneLineNamingThePointer) {
  const BadValue& c = GetParam();
  const auto dir = test::temp_dir(std::string("cli-bad-") + c.name);
  const auto path = dir / "scene.json";
  test::write_text(path, every_key_with(c.pointer, Json::parse(c.value)));
  const test::CliResult r = test::run_cli("validate " + path.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("wisp: error: " + path.string() + ": " + c.where + ": ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(SceneValidation, CliRejectsBadValue, ::testing::ValuesIn(kBadValues),
                         [](const ::testing::TestParamInfo<BadValue>& i) { return std::string(i.param.name); });

// ---------------------------------------------------------------------------
// Cases that are not one changed value.

void expect_invalid(const std::string& text, const std::string& where, const std::string& expected) {
  const Error e = error_of(text);
  EXPECT_EQ(e.kind, Error::Kind::invalid_input);
  EXPECT_EQ(e.where, where);
  EXPECT_NE(e.message.find(expected), std::string::npos) << "message: " << e.message;
}

TEST(SceneValidation, TopLevelMustBeAnObject) {
  expect_invalid("[1, 2]", "<string>: /", "expected an object, got an array");
}

TEST(SceneValidation, UnknownKeyWithNothingCloseListsTheKnownKeys) {
  const Error e = error_of(R"({"solver": {"particle_spacing": 0.05}, "zzzzzzzz": 1})");
  EXPECT_EQ(e.where, "<string>: /zzzzzzzz");
  EXPECT_EQ(e.message.find("did you mean"), std::string::npos) << e.message;
  for (const char* key : {"name", "domain", "ambient", "solver", "compositions", "emitters", "colliders", "output"}) {
    EXPECT_NE(e.message.find(key), std::string::npos) << key << " missing from: " << e.message;
  }
}

TEST(SceneValidation, MissingSolver) {
  expect_invalid(R"({"name": "x", "domain": {}})", "<string>: /solver",
                 R"(missing; the solver section needs at least "particle_spacing" (m))");
}

TEST(SceneValidation, MissingParticleSpacing) {
  expect_invalid(R"({"solver": {"stiffness": 10}})", "<string>: /solver/particle_spacing",
                 "missing; expected the particle spacing in m");
}

TEST(SceneValidation, TooManyCompositions) {
  Json j = Json::parse(R"({"solver": {"particle_spacing": 0.05}})");
  for (int i = 0; i < 256; ++i) j["compositions"][std::string("c").append(std::to_string(i))] = Json::object();
  expect_invalid(j.dump(), "<string>: /compositions", "at most 255 compositions, got 256");
  j["compositions"].erase("c0");
  EXPECT_TRUE(parse_scene(j.dump())) << "255 compositions are allowed";
}

TEST(SceneValidation, EmitterCompositionMustExistAmongTheScenesOwn) {
  // "soot" is a preset, but this scene only defines "smoke" (by default).
  expect_invalid(R"({"solver": {"particle_spacing": 0.05}, "emitters": [{"composition": "soot"}]})",
                 "<string>: /emitters/0/composition", R"(expected one of "smoke", got "soot")");
  expect_invalid(R"({"solver": {"particle_spacing": 0.05}, "emitters": [{"composition": "smok"}]})",
                 "<string>: /emitters/0/composition", R"((did you mean "smoke"?))");
}

TEST(SceneValidation, StopMayEqualStartAndNullMeansNever) {
  auto s = parse_scene(every_key_with("/emitters/0/stop", 0.5));
  ASSERT_TRUE(s) << s.error().text();
  EXPECT_EQ(s->emitters[0].stop, 0.5);
  EXPECT_TRUE(std::isinf(s->emitters[2].stop));
}

TEST(SceneValidation, FixedStepOfExactlyOneFrameIsAccepted) {
  auto s = parse_scene(R"({"solver": {"particle_spacing": 0.05, "time_step": {"fixed": 0.03125}},
                           "output": {"fps": 32}})");
  ASSERT_TRUE(s) << s.error().text();
  EXPECT_FALSE(s->solver.time_step.adaptive);
  EXPECT_FLOAT_EQ(s->solver.time_step.fixed, 0.03125f);
}

TEST(SceneValidation, SpacingOfExactlyHalfTheSmallestSideIsAccepted) {
  auto s = parse_scene(R"({"domain": {"min": [0, 0, 0], "max": [4, 1, 4]}, "solver": {"particle_spacing": 0.5}})");
  ASSERT_TRUE(s) << s.error().text();
  expect_invalid(R"({"domain": {"min": [0, 0, 0], "max": [4, 1, 4]}, "solver": {"particle_spacing": 0.51}})",
                 "<string>: /solver/particle_spacing", "smallest side is 1 m");
}

TEST(SceneValidation, SyntaxErrorGivesLineAndColumn) {
  // The stray comma is on line 3, column 11 (1-based).
  const std::string text = "{\n  \"solver\": {\"particle_spacing\": 0.05},\n  \"name\": ,\n}\n";
  const Error e = error_of(text);
  EXPECT_EQ(e.kind, Error::Kind::invalid_input);
  EXPECT_EQ(e.where, "<string>:3:11");
  EXPECT_NE(e.message.find("invalid JSON"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("unexpected ','"), std::string::npos) << e.message;
  // The parser's own "at line 3, column 11" would repeat `where`.
  EXPECT_EQ(e.message.find("line"), std::string::npos) << e.message;
}

TEST(SceneValidation, SyntaxErrorInAFileNamesTheFileLineAndColumn) {
  const auto dir = test::temp_dir("scene-validation-syntax");
  const auto path = (dir / "broken.json").string();
  test::write_text(path, "{\n  \"solver\": {\n    \"particle_spacing\": 0.05\n  \"name\": \"x\"\n}\n");
  auto s = load_scene_file(path);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, Error::Kind::invalid_input);
  // The parser sees the string "name" on line 4 where it expected ',' or '}'
  // and stops at its last character (column 8).
  EXPECT_EQ(s.error().where, path + ":4:8");
  EXPECT_NE(s.error().message.find("expected '}'"), std::string::npos) << s.error().message;
}

TEST(SceneValidation, TruncatedAndEmptyInput) {
  const Error truncated = error_of("{\"solver\": {\"particle_spacing\": 0.05}");
  EXPECT_EQ(truncated.where, "<string>:1:38");
  EXPECT_NE(truncated.message.find("unexpected end of input"), std::string::npos) << truncated.message;
  const Error empty = error_of("");
  EXPECT_EQ(empty.where, "<string>:1:1");
  EXPECT_NE(empty.message.find("unexpected end of input"), std::string::npos) << empty.message;
}

TEST(SceneValidation, NumberTooLargeForADoubleIsRejected) {
  // JSON has no NaN or infinity, but 1e400 overflows a double; it must be an
  // invalid scene, not a crash or an infinite rate.
  for (const char* value : {"1e400", "-1e400"}) {
    const std::string text =
        std::string(R"({"solver": {"particle_spacing": 0.05}, "emitters": [{"rate": )") + value + "}]}";
    auto s = parse_scene(text);
    ASSERT_FALSE(s) << value << " was accepted";
    EXPECT_EQ(s.error().kind, Error::Kind::invalid_input);
    EXPECT_EQ(s.error().where, "<string>: /emitters/0/rate") << s.error().text();
    EXPECT_NE(s.error().message.find("expected a finite number"), std::string::npos) << s.error().message;
    EXPECT_NE(s.error().message.find(value), std::string::npos) << s.error().message;
  }
  // The same inside an array and in an object key's value deeper down.
  auto g = parse_scene(R"({"solver": {"particle_spacing": 0.05}, "ambient": {"gravity": [0, 1e999, 0]}})");
  ASSERT_FALSE(g);
  EXPECT_EQ(g.error().where, "<string>: /ambient/gravity/1");
}

TEST(SceneValidation, TinyNumbersUnderflowToZeroAndAreCheckedAsZero) {
  // 1e-400 is not an overflow: it reads as 0, which a stiffness may not be.
  expect_invalid(R"({"solver": {"particle_spacing": 0.05, "stiffness": 1e-400}})", "<string>: /solver/stiffness",
                 "expected a number > 0, got 0");
}

TEST(SceneValidation, MissingFile) {
  const auto dir = test::temp_dir("scene-validation-missing");
  const auto path = (dir / "nowhere.json").string();
  auto s = load_scene_file(path);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, Error::Kind::invalid_input);
  EXPECT_EQ(s.error().where, path);
  EXPECT_NE(s.error().message.find("no such scene file"), std::string::npos) << s.error().message;
}

TEST(SceneValidation, FolderGivenAsFile) {
  const auto dir = test::temp_dir("scene-validation-folder");
  auto s = load_scene_file(dir.string());
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, Error::Kind::invalid_input);
  EXPECT_EQ(s.error().where, dir.string());
  EXPECT_NE(s.error().message.find("is a folder, expected a scene file"), std::string::npos) << s.error().message;
}

TEST(SceneValidation, ErrorsInAFileNameTheFileAndThePointer) {
  const auto dir = test::temp_dir("scene-validation-pointer");
  const auto path = (dir / "bad.json").string();
  test::write_text(path, every_key_with("/emitters/0/rate", -1));
  auto s = load_scene_file(path);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().where, path + ": /emitters/0/rate");
  EXPECT_EQ(s.error().text(), path + ": /emitters/0/rate: expected a number >= 0 and <= 1e+09, got -1");
}

// ---------------------------------------------------------------------------
// What a valid scene reads as.

TEST(SceneValidation, EveryKeyIsRead) {
  auto r = parse_scene(kEveryKey);
  ASSERT_TRUE(r) << r.error().text();
  const SceneDef& s = *r;
  EXPECT_EQ(s.name, "every key");
  EXPECT_EQ(s.domain.boundary, Boundary::closed);
  EXPECT_FLOAT_EQ(s.domain.restitution, 0.5f);
  EXPECT_FLOAT_EQ(s.ambient.gravity.z, 0.25f);
  EXPECT_FLOAT_EQ(s.solver.particle_spacing, 0.05f);
  EXPECT_FALSE(s.solver.clamp_pressure);
  EXPECT_EQ(s.solver.neighbours, NeighbourMode::cell_average);
  EXPECT_EQ(s.solver.turbulence.seed, 7u);
  EXPECT_TRUE(s.solver.time_step.adaptive);
  EXPECT_FLOAT_EQ(s.solver.time_step.cfl, 0.3f);

  ASSERT_EQ(s.compositions.size(), 5u);
  EXPECT_EQ(s.compositions[0].name, "smoke");
  EXPECT_EQ(s.compositions[1].name, "dark");
  EXPECT_FLOAT_EQ(s.compositions[1].color.x, 0.15f);  // from the soot preset
  EXPECT_FLOAT_EQ(s.compositions[2].color.y, 0.5f);   // the preset's color overridden

  ASSERT_EQ(s.emitters.size(), 4u);
  EXPECT_EQ(s.emitters[0].composition, 1);
  EXPECT_EQ(s.emitters[1].composition, 0);            // the first composition by default
  EXPECT_EQ(s.emitters[2].composition, 2);
  EXPECT_EQ(s.emitters[1].mode, EmitMode::burst);
  EXPECT_EQ(s.emitters[0].seed, 42u);
  EXPECT_EQ(s.emitters[1].seed, 2u);                  // default: index + 1
  EXPECT_FLOAT_EQ(s.emitters[1].temperature, 290.0f); // default: the ambient temperature
  EXPECT_DOUBLE_EQ(s.emitters[0].stop, 2.5);
  EXPECT_TRUE(std::isinf(s.emitters[1].stop));
  EXPECT_EQ(s.emitters[0].shape.type, ShapeType::disc);
  EXPECT_NEAR(length(s.emitters[0].shape.normal), 1.0f, 1e-6f);  // normalised
  EXPECT_NEAR(s.emitters[0].shape.normal.z / s.emitters[0].shape.normal.x, 3.0f, 1e-5f);

  ASSERT_EQ(s.colliders.size(), 11u);  // plane, box, sphere, then one of each other collider shape but the mesh
  EXPECT_EQ(s.colliders[0].shape.type, ShapeType::plane);
  EXPECT_FLOAT_EQ(s.colliders[0].shape.center.y, 0.01f);  // "point" of a plane
  EXPECT_FLOAT_EQ(s.colliders[0].material.friction, 1.0f);         // rough
  EXPECT_FLOAT_EQ(s.colliders[1].material.friction, 0.1f);         // smooth, overridden
  EXPECT_FLOAT_EQ(s.colliders[1].material.restitution, 0.2f);
  EXPECT_FLOAT_EQ(s.colliders[2].material.friction, ColliderDef{}.material.friction);

  EXPECT_FLOAT_EQ(s.output.fps, 24.0f);
  EXPECT_EQ(s.output.preview_width, 320);
  EXPECT_EQ(s.output.preview_height, 240);
}

TEST(SceneValidation, MinimalSceneGetsEveryDefault) {
  auto r = parse_scene(R"({"solver": {"particle_spacing": 0.05}})");
  ASSERT_TRUE(r) << r.error().text();
  const SceneDef defaults;
  EXPECT_EQ(r->name, "scene");
  EXPECT_FLOAT_EQ(r->solver.stiffness, defaults.solver.stiffness);
  EXPECT_FLOAT_EQ(r->domain.max.y, defaults.domain.max.y);
  ASSERT_EQ(r->compositions.size(), 1u);
  EXPECT_EQ(r->compositions[0].name, "smoke");
  EXPECT_TRUE(r->emitters.empty());
  EXPECT_TRUE(r->colliders.empty());

  const Json j = Json::parse(scene_to_json(*r));
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "domain", "ambient", "solver", "compositions", "emitters",
                                            "colliders", "output"}));
  EXPECT_EQ(j["domain"]["boundary"], "open");
  EXPECT_EQ(j["domain"]["max"], Json::parse("[1, 3, 1]"));
  EXPECT_EQ(j["ambient"]["temperature"], 293.15);
  EXPECT_EQ(j["solver"]["particle_spacing"], 0.05);
  EXPECT_EQ(j["solver"]["smoothing_ratio"], 1.5);
  EXPECT_EQ(j["solver"]["turbulence"]["seed"], 1);
  EXPECT_EQ(j["solver"]["neighbours"], "exact");
  EXPECT_EQ(j["solver"]["time_step"], Json::parse(R"({"max": 0.004, "cfl": 0.4})"));
  // The default composition is air at the ambient temperature, without aerosol.
  const Json& smoke = j["compositions"]["smoke"];
  EXPECT_EQ(smoke["species"], Json::parse(R"({"air": 1})"));
  EXPECT_EQ(smoke["temperature"], 293.15);
  EXPECT_EQ(smoke["cooling_rate"], 0.3);
  EXPECT_EQ(smoke["aerosol"]["loading"], 0);
  EXPECT_EQ(smoke["color"], Json::parse("[0.8, 0.8, 0.8]"));
  EXPECT_EQ(j["output"], Json::parse(R"({"fps": 30, "frames": 150, "preview_every": 10, "preview_size": [640, 480],
                                          "preview_color": "temperature", "checkpoint_every": 0,
    "render": {"enabled": false, "every": 1, "size": [640, 480],
               "light": {"type": "directional", "direction": [-0.5, -1, -0.35], "position": [0, 3, 0],
                         "color": [1, 0.96, 0.9], "intensity": 3},
               "sky": {"color": [0.55, 0.65, 0.8], "intensity": 0.35}, "background": [0.62, 0.68, 0.76],
               "ground": true, "ground_color": [0.42, 0.4, 0.37], "voxel": 0, "step": 0.5, "shadows": true,
               "video": ""},
    "export": {"vdb": false, "vtk": false, "vtk_format": "vtp", "every": 1, "voxel": 0}})"));
}

TEST(SceneValidation, DeeplyNestedJsonIsRefusedWithItsPointer) {
  std::string deep = "1";
  for (int k = 0; k < 40; ++k) deep = "[" + deep + "]";
  auto s = parse_scene(R"({"solver": {"particle_spacing": 0.05}, "name": )" + deep + "}");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("nested more than 32 levels deep"), std::string::npos) << s.error().text();
  EXPECT_NE(s.error().where.find(": /name/0/0/0"), std::string::npos) << s.error().where;
}

TEST(SceneValidation, AHugeArrayIsRefusedAtTheEntryPastTheLimit) {
  std::string many;
  for (int k = 0; k <= 10000; ++k) many += k ? ",{}" : "{}";
  auto s = parse_scene(R"({"solver": {"particle_spacing": 0.05}, "emitters": [)" + many + "]}");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("an array of more than 10000 entries"), std::string::npos) << s.error().text();
  EXPECT_NE(s.error().where.find(": /emitters/10000"), std::string::npos) << s.error().where;
}

TEST(SceneValidation, AnOversizedSceneFileIsRefusedBeforeItIsRead) {
  const auto dir = test::temp_dir("scene-validation-big");
  const auto path = (dir / "big.json").string();
  {
    std::ofstream out(path, std::ios::binary);
    out << R"({"solver": {"particle_spacing": 0.05}, "name": ")" << std::string(17u << 20, 'x') << "\"}";
  }
  auto s = load_scene_file(path);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().where, path);
  EXPECT_NE(s.error().message.find("is 17.0 MB; a scene file is at most 16 MB"), std::string::npos) << s.error().text();
}

TEST(SceneValidation, NameDefaultsToTheFileStem) {
  const auto dir = test::temp_dir("scene-validation-stem");
  const auto path = (dir / "my_plume.json").string();
  test::write_text(path, R"({"solver": {"particle_spacing": 0.05}})");
  auto s = load_scene_file(path);
  ASSERT_TRUE(s) << s.error().text();
  EXPECT_EQ(s->name, "my_plume");
}

// ---------------------------------------------------------------------------
// Round trip: the resolved JSON is a scene that resolves to itself.

void expect_round_trip(const SceneDef& scene) {
  const std::string once = scene_to_json(scene);
  auto again = parse_scene(once);
  ASSERT_TRUE(again) << again.error().text() << "\n" << once;
  EXPECT_EQ(scene_to_json(*again), once);
}

TEST(SceneValidation, DefaultSceneRoundTrips) {
  auto s = load_scene_file(test::source_path("scenes/default.json"));
  ASSERT_TRUE(s) << s.error().text();
  expect_round_trip(*s);
}

TEST(SceneValidation, EveryKeySceneRoundTrips) {
  auto s = parse_scene(kEveryKey);
  ASSERT_TRUE(s) << s.error().text();
  expect_round_trip(*s);
  // Not only stable: the values are the ones written.
  const Json j = Json::parse(scene_to_json(*s));
  EXPECT_EQ(j["name"], "every key");
  EXPECT_EQ(j["solver"]["neighbours"], "cell_average");
  EXPECT_EQ(j["solver"]["clamp_pressure"], false);
  EXPECT_EQ(j["compositions"]["dark"]["color"], Json::parse("[0.15, 0.14, 0.13]"));
  EXPECT_EQ(j["emitters"][0]["composition"], "dark");
  EXPECT_EQ(j["emitters"][0]["stop"], 2.5);
  EXPECT_TRUE(j["emitters"][1]["stop"].is_null());
  EXPECT_EQ(j["colliders"][0]["friction"], 1.0);
  EXPECT_EQ(j["output"]["preview_size"], Json::parse("[320, 240]"));
}

TEST(SceneValidation, FixedTimeStepSceneRoundTrips) {
  auto s = parse_scene(every_key_with("/solver/time_step", Json::parse(R"({"fixed": 0.0015})")));
  ASSERT_TRUE(s) << s.error().text();
  expect_round_trip(*s);
  const Json j = Json::parse(scene_to_json(*s));
  EXPECT_EQ(j["solver"]["time_step"], Json::parse(R"({"fixed": 0.0015})"));
}

TEST(SceneValidation, UnnormalisedDirectionsRoundTrip) {
  // A normal is stored normalised; reading that back must not move it again.
  std::vector<Json> normals = {Json::parse("[1, 1, 0]"), Json::parse("[1, 2, 3]"), Json::parse("[0.3, -7, 0.01]"),
                                Json::parse("[-1, -1, -1]"), Json::parse("[3, 4, 0]")};
  // And a spread of awkward ones, the same every run.
  for (int k = 1; k <= 200; ++k) {
    normals.push_back(Json::array({std::sin(k * 1.7), std::cos(k * 0.37) * 3.1, std::sin(k * 0.11) * 0.07 + 0.001}));
  }
  for (const Json& normal : normals) {
    SCOPED_TRACE(normal.dump());
    Json j = Json::parse(kEveryKey);
    j["emitters"][0]["shape"]["normal"] = normal;
    j["colliders"][0]["shape"]["normal"] = normal;
    auto s = parse_scene(j.dump());
    ASSERT_TRUE(s) << s.error().text();
    EXPECT_NEAR(length(s->emitters[0].shape.normal), 1.0f, 1e-6f);
    expect_round_trip(*s);
    if (HasFailure()) break;
  }
}

}  // namespace
}  // namespace wisp

namespace wisp {
namespace {

TEST(SceneValidationDuplicates, ADuplicateKeyIsAnErrorNamingIt) {
  const Error e = error_of(R"({"solver": {"particle_spacing": 0.02, "drag": 1, "drag": 2}})");
  EXPECT_EQ(e.kind, Error::Kind::invalid_input);
  EXPECT_EQ(e.where, "<string>: /solver/drag");
  EXPECT_NE(e.message.find("duplicate key \"drag\""), std::string::npos) << e.message;
  const Error nested = error_of(
      R"({"solver": {"particle_spacing": 0.02}, "emitters": [{}, {"rate": 1, "shape": {"type": "point", "type": "box"}}]})");
  EXPECT_EQ(nested.where, "<string>: /emitters/1/shape/type");
  // Equal keys in different objects are fine.
  EXPECT_TRUE(parse_scene(R"({"solver": {"particle_spacing": 0.02}, "emitters": [{"rate": 1}, {"rate": 2}]})"));
}

}  // namespace
}  // namespace wisp

namespace wisp {
namespace {

constexpr const char* kMeshMissing =
    R"({"solver": {"particle_spacing": 0.02}, "colliders": [{"shape": {"type": "sphere", "radius": 0.1}},
        {"shape": {"type": "mesh", "file": "no-such-folder/kettle.obj"}}]})";

TEST(CompiledScene, TheDefinitionsLoadWithoutTheMeshAndCompilingNamesTheShapeThatFails) {
  auto def = parse_scene(kMeshMissing, "kettle.json");
  ASSERT_TRUE(def) << def.error().text();
  auto compiled = compile_scene(*def, "kettle.json");
  ASSERT_FALSE(compiled);
  EXPECT_EQ(compiled.error().kind, Error::Kind::invalid_input);
  EXPECT_EQ(compiled.error().where, "kettle.json: /colliders/1/shape");
  EXPECT_NE(compiled.error().message.find("no such mesh file"), std::string::npos) << compiled.error().message;
}

TEST(CompiledScene, OtherOutputSettingsShareTheSolids) {
  auto def = parse_scene(R"({"solver": {"particle_spacing": 0.02},
                            "colliders": [{"shape": {"type": "box", "size": [0.2, 0.2, 0.2]}}]})");
  ASSERT_TRUE(def) << def.error().text();
  auto compiled = compile_scene(*def);
  ASSERT_TRUE(compiled) << compiled.error().text();
  OutputDef output = (*compiled)->def().output;
  output.frames = 3;
  const auto fewer = (*compiled)->with_output(output);
  EXPECT_EQ(fewer->def().output.frames, 3);
  EXPECT_NE((*compiled)->def().output.frames, 3);
  ASSERT_EQ(fewer->collider_count(), 1u);
  EXPECT_EQ(&fewer->solid(0), &(*compiled)->solid(0));
}

}  // namespace
}  // namespace wisp
