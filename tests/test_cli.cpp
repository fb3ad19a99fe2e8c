// The wisp command end to end: exit codes, what goes to stdout and stderr,
// and what a run leaves on disk.
#include <gtest/gtest.h>
#include <unistd.h>
#include <signal.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_process.h"
#include "support.h"
#include "wisp/presets.h"
#include "wisp/io.h"
#include "wisp/run.h"

namespace wisp {
namespace {

namespace fs = std::filesystem;
using test::lines_of;
using test::run_cli;
using test::shell_word;

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// One error, reported as one line: what scripts and log scrapers rely on.
void expect_one_error_line(const test::CliResult& r, const std::string& must_contain) {
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << "stderr:\n" << r.err;
  EXPECT_TRUE(starts_with(lines[0], "wisp: error: ")) << lines[0];
  EXPECT_NE(lines[0].find(must_contain), std::string::npos) << lines[0] << "\nexpected to contain: " << must_contain;
  EXPECT_EQ(r.err.back(), '\n');
}

// A scene that is wrong in one place only: /emitters/0/rate.
const char* const kInvalidScene = R"({
  "solver": {"particle_spacing": 0.05},
  "emitters": [{"shape": {"type": "sphere", "radius": 0.1}, "rate": -5}]
})";

// ---------------------------------------------------------------------------
// Arguments

TEST(Cli, HelpPrintsUsageAndTheSubcommands) {
  const auto r = run_cli("--help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Usage:"), std::string::npos) << r.out;
  for (const char* sub : {"run", "validate", "presets", "bench"}) {
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub << " missing from:\n" << r.out;
  }
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos) << r.out;
}

TEST(Cli, SubcommandHelpListsItsOptions) {
  const auto r = run_cli("run --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* opt : {"--out", "--frames", "--threads", "--quiet"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt << " missing from:\n" << r.out;
  }
}

TEST(Cli, VersionPrintsTheVersion) {
  const auto r = run_cli("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("wisp ") + WISP_VERSION + "\n");
}

TEST(Cli, NoSubcommandIsInvalid) {
  const auto r = run_cli("");
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "subcommand");
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(Cli, UnknownSubcommandIsNamed) {
  const auto r = run_cli("valdate scene.json");
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "valdate");
}

TEST(Cli, UnknownFlagIsNamed) {
  const auto r = run_cli("validate " + shell_word(test::source_path("scenes/default.json")) + " --bogus");
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "--bogus");
}

TEST(Cli, ZeroThreadsIsInvalid) {
  const auto r = run_cli("run " + shell_word(test::source_path("scenes/default.json")) + " --threads 0");
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "--threads");
  EXPECT_NE(r.err.find("1 to"), std::string::npos) << "should say the lowest allowed value: " << r.err;
}

TEST(Cli, NegativeFramesIsInvalid) {
  const auto dir = test::temp_dir("cli-negative-frames");
  const auto r =
      run_cli("run " + shell_word(test::source_path("scenes/default.json")) + " --frames -1 --out " + shell_word(dir / "o"));
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "--frames");
  EXPECT_FALSE(fs::exists(dir / "o")) << "nothing may run on bad arguments";
}

TEST(Cli, NonNumericFramesIsInvalid) {
  const auto r = run_cli("run " + shell_word(test::source_path("scenes/default.json")) + " --frames many");
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "--frames");
}

TEST(Cli, RunWithoutSceneIsInvalid) {
  const auto r = run_cli("run");
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "scene");
}

// ---------------------------------------------------------------------------
// validate

TEST(Cli, ValidatePrintsTheSummary) {
  const std::string path = test::source_path("scenes/default.json");
  const auto r = run_cli("validate " + shell_word(path));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find(path + ": valid scene \"plume under a plate\""), std::string::npos) << r.out;
  // The default scene emits 3000/s for 4 s with a 6 s lifetime: 12000 alive at t = 4 s at most.
  EXPECT_NE(r.out.find("particles at peak: 12000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("memory estimate:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" MB"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("time step:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("adaptive, at most 4 ms, CFL 0.4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("151 frames at 30 fps"), std::string::npos) << r.out;
}

TEST(Cli, ValidateSaysWhatEachCompositionWeighsAndWhichWayItGoes) {
  const auto r = run_cli("validate " + test::source_path("scenes/smoke_through_fog.json"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto fog = r.out.find("composition fog: "), smoke = r.out.find("composition smoke: ");
  ASSERT_NE(fog, std::string::npos) << r.out;
  ASSERT_NE(smoke, std::string::npos) << r.out;
  // Cold CO2 fog sinks; hot wood smoke rises.
  EXPECT_NE(r.out.substr(fog, smoke - fog).find("buoyancy -"), std::string::npos) << r.out;
  EXPECT_NE(r.out.substr(smoke).find("buoyancy +"), std::string::npos) << r.out;
}

TEST(Cli, ValidateOfAFixedStepSceneSaysFixed) {
  const auto dir = test::temp_dir("cli-validate-fixed");
  test::write_text(dir / "fixed.json", R"({"solver": {"particle_spacing": 0.05, "time_step": {"fixed": 0.0025}}})");
  const auto r = run_cli("validate " + shell_word(dir / "fixed.json"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("time step:         2.5 ms (fixed)"), std::string::npos) << r.out;
}

TEST(Cli, ValidateOfAnInvalidSceneNamesThePointer) {
  const auto dir = test::temp_dir("cli-validate-invalid");
  const auto path = dir / "bad.json";
  test::write_text(path, kInvalidScene);
  const auto r = run_cli("validate " + shell_word(path));
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, path.string() + ": /emitters/0/rate: expected a number >= 0 and <= 1e+09, got -5");
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(Cli, ValidateOfASyntaxErrorNamesLineAndColumn) {
  const auto dir = test::temp_dir("cli-validate-syntax");
  const auto path = dir / "broken.json";
  test::write_text(path, "{\n  \"solver\": {\"particle_spacing\": 0.05},\n  \"name\": ,\n}\n");
  const auto r = run_cli("validate " + shell_word(path));
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, path.string() + ":3:11: invalid JSON");
}

TEST(Cli, ValidateOfAMissingFileSaysSo) {
  const auto dir = test::temp_dir("cli-validate-missing");
  const auto r = run_cli("validate " + shell_word(dir / "nowhere.json"));
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, (dir / "nowhere.json").string() + ": no such scene file");
}

TEST(Cli, ValidateOfAHugeNumberIsInvalidNotAnInternalError) {
  const auto dir = test::temp_dir("cli-validate-overflow");
  const auto path = dir / "huge.json";
  test::write_text(path, R"({"solver": {"particle_spacing": 0.05, "stiffness": 1e400}})");
  const auto r = run_cli("validate " + shell_word(path));
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, path.string() + ": /solver/stiffness: expected a finite number");
}

// ---------------------------------------------------------------------------
// Mesh files: a damaged one is an invalid scene (exit 2), and the message names
// the scene, the collider, the file, and the line or triangle.

// A binary STL of `triangles` (each three corners), whose header says `count`
// triangles, cut after `keep` bytes (all of it when keep is 0).
std::string binary_stl(const std::vector<std::array<float, 9>>& triangles, uint32_t count, std::size_t keep = 0) {
  std::string bytes = "wisp test mesh";
  bytes.resize(80, ' ');
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : triangles) {
    const float normal[3] = {0, 0, 0};
    bytes.append(reinterpret_cast<const char*>(normal), sizeof normal);
    bytes.append(reinterpret_cast<const char*>(t.data()), sizeof(float) * t.size());
    bytes.append(2, '\0');
  }
  if (keep > 0) bytes.resize(keep);
  return bytes;
}

// Runs `validate` and `run` on a scene whose one collider is the mesh `file`;
// both must refuse it with exit code 2, one error line containing `says`, and
// no output folder.
void expect_mesh_refused(const fs::path& dir, const std::string& file, const std::string& says) {
  const fs::path scene = dir / ("scene-" + file + ".json");
  test::write_text(scene, R"({"solver": {"particle_spacing": 0.05},
    "colliders": [{"shape": {"type": "mesh", "file": ")" + file + R"("}}]})");
  const std::string where = scene.string() + ": /colliders/0/shape: " + (dir / file).string() + says;
  for (const std::string sub : {"validate", "run"}) {
    SCOPED_TRACE(sub + " " + file);
    const fs::path out = dir / ("out-" + file);
    const auto r = run_cli(sub + " " + shell_word(scene) + (sub == "run" ? " --quiet --out " + shell_word(out) : ""));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    expect_one_error_line(r, where);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(out)) << "nothing may run on a damaged mesh";
  }
}

TEST(Cli, AMissingMeshFileIsNamed) {
  const auto dir = test::temp_dir("cli-mesh-missing");
  expect_mesh_refused(dir, "nowhere.obj", ": no such mesh file");
}

TEST(Cli, AnObjWithANonNumericCoordinateNamesItsLine) {
  const auto dir = test::temp_dir("cli-mesh-obj");
  // A tetrahedron whose third vertex, on line 4, has a letter for y.
  test::write_text(dir / "bad.obj", "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1x 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  expect_mesh_refused(dir, "bad.obj", ":4: vertex coordinate \"1x\" is not a finite number");
}

TEST(Cli, ACutShortBinaryStlSaysSoWithItsSize) {
  const auto dir = test::temp_dir("cli-mesh-stl-cut");
  const std::array<float, 9> tri{0, 0, 0, 1, 0, 0, 0, 1, 0};
  // Four triangles promised (284 bytes), two and a bit written.
  test::write_text(dir / "cut.stl", binary_stl({tri, tri, tri, tri}, 4, 84 + 2 * 50 + 20));
  expect_mesh_refused(dir, "cut.stl", ": is a binary STL of 204 bytes, but its header's 4 triangles need 284 (is it cut short?)");
}

TEST(Cli, ABinaryStlWithANonFiniteCornerNamesItsTriangle) {
  const auto dir = test::temp_dir("cli-mesh-stl-nan");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::array<float, 9> good{0, 0, 0, 1, 0, 0, 0, 1, 0}, bad{0, 0, 0, 1, nan, 0, 0, 1, 0};
  test::write_text(dir / "nan.stl", binary_stl({good, good, bad, good}, 4));
  expect_mesh_refused(dir, "nan.stl", ": triangle 3: corner 2 has a coordinate that is not a finite number");
}

// ---------------------------------------------------------------------------
// presets

TEST(Cli, PresetsListsCompositionsAndMaterials) {
  const auto r = run_cli("presets");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto comps = r.out.find("Compositions");
  const auto mats = r.out.find("Materials");
  ASSERT_NE(comps, std::string::npos) << r.out;
  ASSERT_NE(mats, std::string::npos) << r.out;
  EXPECT_LT(comps, mats);
  for (const auto& p : composition_presets()) {
    const auto at = r.out.find("  " + p.name + ":");
    EXPECT_TRUE(at != std::string::npos && at > comps && at < mats) << p.name << " not a composition in:\n" << r.out;
    // Each of its values is listed with its source.
    for (const auto& v : p.values) {
      const std::string line = v.key + std::string(25 - std::min<std::size_t>(25, v.key.size()), ' ') + " " + v.value;
      EXPECT_NE(r.out.find(line, at), std::string::npos) << p.name << ": " << line;
      EXPECT_NE(r.out.find("source: " + v.source, at), std::string::npos) << p.name << ": " << v.source;
    }
  }
  const auto species = r.out.find("Gas species");
  ASSERT_NE(species, std::string::npos);
  EXPECT_NE(r.out.find("CO2                  0.0440095 kg/mol", species), std::string::npos) << r.out;
  for (const char* name : {"  smooth:", "  default:", "  rough:", "  glass:", "  polished_steel:", "  wood:", "  concrete:",
                           "  fabric_mesh:", "  ice:", "  hot_plate:", "  charcoal_filter:"}) {
    const auto at = r.out.find(name);
    EXPECT_TRUE(at != std::string::npos && at > mats) << name << " not a material in:\n" << r.out;
  }
  // Every value comes with its source.
  EXPECT_NE(r.out.find("friction                  1\n"), std::string::npos) << r.out;
}

// ---------------------------------------------------------------------------
// run: one short real run, shared by the tests that look at what it left.

class CliRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Each test runs in a process of its own, possibly beside the others: one folder per process.
    dir_ = new fs::path(test::temp_dir("cli-run-" + std::to_string(::getpid())));
    result_ = new test::CliResult(
        run_cli("run " + shell_word(test::source_path("scenes/default.json")) + " --frames 3 --out " + shell_word(out()) +
                " --quiet --threads 2"));
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*dir_, ec);
    delete result_;
    delete dir_;
  }
  static fs::path out() { return *dir_ / "out"; }
  static const test::CliResult& result() { return *result_; }

  // Every file under the output folder with its size and modification time.
  static std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> snapshot() {
    std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> files;
    for (const auto& e : fs::recursive_directory_iterator(out())) {
      if (e.is_regular_file()) files[e.path().string()] = {e.file_size(), e.last_write_time()};
    }
    return files;
  }

 private:
  static fs::path* dir_;
  static test::CliResult* result_;
};

fs::path* CliRun::dir_ = nullptr;
test::CliResult* CliRun::result_ = nullptr;

TEST_F(CliRun, ExitsZeroQuietlyAndSaysWhereTheFilesAre) {
  EXPECT_EQ(result().exit_code, 0) << result().err;
  EXPECT_TRUE(result().err.empty()) << "--quiet prints no progress: " << result().err;
  EXPECT_NE(result().out.find("plume under a plate: 4 frames"), std::string::npos) << result().out;
  EXPECT_NE(result().out.find(out().string() + "/stats.jsonl"), std::string::npos) << result().out;
}

TEST_F(CliRun, WritesEveryFrame) {
  for (int f = 0; f <= 3; ++f) {
    const fs::path p = out() / "frames" / frame_file_name(f);
    ASSERT_TRUE(fs::is_regular_file(p)) << p;
    auto t = read_ply(p.string());
    ASSERT_TRUE(t) << t.error().text();
  }
  EXPECT_FALSE(fs::exists(out() / "frames" / frame_file_name(4)));
  // The emitter starts at t = 0, so later frames have particles.
  auto last = read_ply((out() / "frames" / frame_file_name(3)).string());
  ASSERT_TRUE(last);
  EXPECT_GT(last->rows, 0u);
}

TEST_F(CliRun, PlyHeaderListsTheAttributesInOrder) {
  const std::string text = test::read_text(out() / "frames" / frame_file_name(3));
  const auto end = text.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  std::vector<std::string> props;
  for (const auto& line : lines_of(text.substr(0, end))) {
    if (starts_with(line, "property ")) props.push_back(line);
  }
  const std::vector<std::string> expected = {
      "property float x",       "property float y",           "property float z",
      "property float vx",      "property float vy",          "property float vz",
      "property float density", "property float pressure",    "property float temperature",
      "property float age",     "property uchar composition", "property uint id",
      // The mixture's (compositions): mass, derived gas state, then one mass fraction per species
      // and one per composition that carries aerosol.
      "property float mass",    "property float molar_mass",  "property float loading",
      "property float visibility", "property float Y_air", "property float aerosol_smoke"};
  EXPECT_EQ(props, expected);
  EXPECT_TRUE(starts_with(text, "ply\nformat binary_little_endian 1.0\n")) << text.substr(0, 40);
}

TEST_F(CliRun, StatsHaveOneParseableLinePerFrame) {
  const auto lines = lines_of(test::read_text(out() / "stats.jsonl"));
  ASSERT_EQ(lines.size(), 4u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    SCOPED_TRACE(lines[i]);
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(lines[i]));
    for (const char* key : {"frame", "time", "particles", "steps", "dt", "kinetic_energy", "centroid", "temperature",
                            "by_composition", "wall_seconds"}) {
      EXPECT_TRUE(j.contains(key)) << key;
    }
    EXPECT_EQ(j["frame"], static_cast<int>(i));
    EXPECT_NEAR(j["time"].get<double>(), static_cast<double>(i) / 30.0, 1e-9);
    ASSERT_TRUE(j["centroid"].is_array());
    EXPECT_EQ(j["centroid"].size(), 3u);
    for (const char* key : {"min", "mean", "max"}) EXPECT_TRUE(j["temperature"].contains(key)) << key;
    EXPECT_LE(j["temperature"]["min"].get<double>(), j["temperature"]["mean"].get<double>());
    EXPECT_LE(j["temperature"]["mean"].get<double>(), j["temperature"]["max"].get<double>());
    ASSERT_TRUE(j["by_composition"].contains("smoke"));
    EXPECT_EQ(j["by_composition"]["smoke"], j["particles"]);
    // Each line's particle count matches its frame file.
    auto t = read_ply((out() / "frames" / frame_file_name(static_cast<int>(i))).string());
    ASSERT_TRUE(t);
    EXPECT_EQ(j["particles"].get<std::size_t>(), t->rows);
  }
}

TEST_F(CliRun, WritesTheResolvedSceneWithTheFramesOverride) {
  const fs::path p = out() / "scene.resolved.json";
  ASSERT_TRUE(fs::is_regular_file(p));
  auto s = load_scene_file(p.string());
  ASSERT_TRUE(s) << s.error().text();
  EXPECT_EQ(s->name, "plume under a plate");
  EXPECT_EQ(s->output.frames, 3);
}

TEST_F(CliRun, WritesTheFirstAndLastPreview) {
  // preview_every is 10: frame 0, and the last frame (3) always.
  EXPECT_TRUE(fs::is_regular_file(out() / "previews" / preview_file_name(0)));
  EXPECT_TRUE(fs::is_regular_file(out() / "previews" / preview_file_name(3)));
  EXPECT_FALSE(fs::exists(out() / "previews" / preview_file_name(1)));
  EXPECT_FALSE(fs::exists(out() / "previews" / preview_file_name(2)));
  const std::string png = test::read_text(out() / "previews" / preview_file_name(3));
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST_F(CliRun, FailedValidationLeavesAnEarlierRunUntouched) {
  ASSERT_EQ(result().exit_code, 0);
  const auto before = snapshot();
  ASSERT_FALSE(before.empty());
  const fs::path bad = out().parent_path() / "bad.json";
  test::write_text(bad, kInvalidScene);
  const auto r = run_cli("run " + shell_word(bad) + " --out " + shell_word(out()) + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, bad.string() + ": /emitters/0/rate");
  EXPECT_EQ(snapshot(), before) << "a scene that does not validate must not touch the output folder";
}

TEST(Cli, FailedValidationCreatesNoOutputFolder) {
  const auto dir = test::temp_dir("cli-run-invalid");
  test::write_text(dir / "bad.json", kInvalidScene);
  const auto r = run_cli("run " + shell_word(dir / "bad.json") + " --out " + shell_word(dir / "never") + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  expect_one_error_line(r, "/emitters/0/rate: expected a number >= 0 and <= 1e+09, got -5");
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(dir / "never"));
}

TEST(Cli, UnwritableOutputFolderExitsFour) {
  const auto dir = test::temp_dir("cli-run-unwritable");
  test::write_text(dir / "blocker", "a regular file, not a folder");
  const fs::path target = dir / "blocker" / "out";
  const auto r = run_cli("run " + shell_word(test::source_path("scenes/default.json")) + " --frames 1 --out " +
                         shell_word(target) + " --quiet");
  EXPECT_EQ(r.exit_code, 4);
  expect_one_error_line(r, target.string());
  EXPECT_NE(r.err.find("cannot create folder"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_text(dir / "blocker"), "a regular file, not a folder");
}

// ---------------------------------------------------------------------------
// Progress: plain lines for logs, a bar redrawn in place on a terminal.

TEST(Cli, ProgressIsPlainLinesWhenStderrIsNotATerminal) {
  const auto dir = test::temp_dir("cli-progress-plain");
  const auto r = run_cli("run " + shell_word(test::source_path("scenes/default.json")) + " --frames 20 --out " +
                         shell_word(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no bar redraws in a log";
  const auto lines = lines_of(r.err);
  ASSERT_GE(lines.size(), 3u) << r.err;
  for (const auto& l : lines) EXPECT_TRUE(starts_with(l, "wisp: frame ")) << l;
  EXPECT_TRUE(starts_with(lines.front(), "wisp: frame 0/20")) << lines.front();
  EXPECT_TRUE(starts_with(lines.back(), "wisp: frame 20/20")) << lines.back();
  EXPECT_NE(lines.back().find("particles"), std::string::npos);
  EXPECT_NE(lines.back().find("steps/s"), std::string::npos);
  EXPECT_NE(lines.back().find("left"), std::string::npos);
}

TEST(Cli, ProgressIsABarOnATerminal) {
  // `script` runs the command on a pseudo-terminal and copies what it shows.
  const auto dir = test::temp_dir("cli-progress-bar");
  const auto shown = dir / "terminal.txt";
  const std::string cmd = std::string(wisp::test::cli_path()) + " run " + shell_word(test::source_path("scenes/default.json")) +
                          " --frames 6 --out " + shell_word(dir / "out");
  // Double quotes outside, so the single-quoted words inside reach script's shell intact.
  const std::string wrapped = "script -qec \"" + cmd + "\" /dev/null > " + shell_word(shown) + " 2>&1";
  ASSERT_EQ(std::system(wrapped.c_str()), 0);
  const std::string text = test::read_text(shown);
  EXPECT_NE(text.find("\r["), std::string::npos) << text;
  EXPECT_NE(text.find("frame 6/6"), std::string::npos) << text;
  EXPECT_NE(text.find("########################"), std::string::npos) << "a full bar at the end: " << text;
  EXPECT_EQ(text.find("wisp: frame "), std::string::npos) << "no plain lines on a terminal";
}

// ---------------------------------------------------------------------------
// Divergence: a stiff fluid with a long fixed step, packed to twice its rest
// density by two overlapping bursts at t = 0.05 s. Frames 0 and 1 (t = 0 and
// 1/30 s) are written before the bursts, with a few particles from a gentle
// continuous emitter; the steps after the bursts explode.

const char* const kDivergingScene = R"({
  "name": "blow up",
  "domain": {"min": [-0.5, 0, -0.5], "max": [0.5, 1, 0.5], "boundary": "closed"},
  "compositions": {"smoke": {"aerosol": {"loading": 0.005}}}, "solver": {"particle_spacing": 0.05, "stiffness": 1e6, "time_step": {"fixed": 0.01}},
  "emitters": [
    {"mode": "burst", "start": 0.05, "shape": {"type": "box", "center": [0, 0.5, 0], "size": [0.3, 0.3, 0.3]}},
    {"mode": "burst", "start": 0.05, "position_jitter": 0.3,
     "shape": {"type": "box", "center": [0.01, 0.5, 0], "size": [0.3, 0.3, 0.3]}},
    {"rate": 300, "shape": {"type": "sphere", "center": [0, 0.2, 0], "radius": 0.1}}
  ],
  "output": {"fps": 30, "frames": 10, "preview_every": 0}
})";

TEST(Cli, ASceneThatWouldNotFitInMemoryIsRefusedUnlessForced) {
  const auto dir = test::temp_dir("cli-run-memory");
  // 1e9 particles/s for 1000 s, under a particle limit as high as it goes: far beyond any machine.
  test::write_text(dir / "huge.json", R"({
    "domain": {"min": [-100, 0, -100], "max": [100, 100, 100]},
    "compositions": {"smoke": {"aerosol": {"loading": 0.005}}}, "solver": {"particle_spacing": 0.05, "max_particles": 4000000000},
    "emitters": [{"rate": 1e9, "lifetime": 1000, "velocity": [0, 500, 0],
                  "shape": {"type": "sphere", "center": [0, 50, 0], "radius": 10}}],
    "output": {"fps": 1, "frames": 1000}
  })");
  const fs::path out = dir / "out";
  const auto r = run_cli("run " + shell_word(dir / "huge.json") + " --out " + shell_word(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_TRUE(starts_with(lines[0], "wisp: error: " + (dir / "huge.json").string() + ": the run would need about "))
      << lines[0];
  EXPECT_NE(lines[0].find("available"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("--force"), std::string::npos) << lines[0];
  EXPECT_FALSE(fs::exists(out));  // refused before anything was written
  // With --force the guard lets it through; an output folder that cannot be
  // made then stops it, so the test does not try to fill the memory.
  const auto forced = run_cli("run " + shell_word(dir / "huge.json") + " --out /proc/wisp-cannot --quiet --force");
  EXPECT_EQ(forced.exit_code, 4) << forced.err;
}

TEST(Cli, FrameFilesThatWouldNotFitOnTheDiskAreRefused) {
  const auto dir = test::temp_dir("cli-run-disk");
  // A million particles for ten million frames: petabytes.
  test::write_text(dir / "long.json", R"({
    "domain": {"min": [-2, 0, -2], "max": [2, 4, 2]},
    "compositions": {"smoke": {"aerosol": {"loading": 0.005}}}, "solver": {"particle_spacing": 0.02},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0, 1, 0], "size": [2, 2, 2]}}],
    "output": {"fps": 30, "frames": 10000000}
  })");
  const fs::path out = dir / "out";
  const auto r = run_cli("run " + shell_word(dir / "long.json") + " --out " + shell_word(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_TRUE(starts_with(lines[0], "wisp: error: " + out.string() + ": the run writes up to ")) << lines[0];
  EXPECT_NE(lines[0].find("free"), std::string::npos) << lines[0];
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, ResumeContinuesARunFromItsCheckpointAndSaysSo) {
  const auto dir = test::temp_dir("cli-run-resume");
  test::write_text(dir / "cp.json", R"({
    "compositions": {"smoke": {"aerosol": {"loading": 0.005}}}, "solver": {"particle_spacing": 0.05},
    "emitters": [{"rate": 300, "shape": {"type": "disc", "center": [0, 0.1, 0], "radius": 0.1}, "temperature": 500}],
    "output": {"fps": 30, "frames": 6, "preview_every": 0, "checkpoint_every": 2}
  })");
  const std::string scene = shell_word(dir / "cp.json");
  const fs::path out = dir / "out";
  auto r = run_cli("run " + scene + " --out " + shell_word(out) + " --frames 3 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "checkpoints" / checkpoint_file_name(2)));
  r = run_cli("run " + scene + " --resume " + shell_word(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("resumed from the checkpoint of frame 2"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "frames" / frame_file_name(6)));
  EXPECT_EQ(lines_of(test::read_text(out / "stats.jsonl")).size(), 7u);
  // --resume names its own folder; another --out beside it is an error.
  r = run_cli("run " + scene + " --resume " + shell_word(out) + " --out " + shell_word(dir / "elsewhere") + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, "--resume: continues the run in its own folder");
}

// --checkpoint-every sets output.checkpoint_every for one run, and a resumed
// run may checkpoint at another interval; what a killed run left half-written
// is cleared away.
TEST(Cli, CheckpointEveryIsAFlagTooAndResumeClearsHalfWrittenFiles) {
  const auto dir = test::temp_dir("cli-run-checkpoint-every");
  test::write_text(dir / "cp.json", R"({
    "compositions": {"smoke": {"aerosol": {"loading": 0.005}}}, "solver": {"particle_spacing": 0.05},
    "emitters": [{"rate": 300, "velocity": [0, 0.5, 0], "shape": {"type": "disc", "center": [0, 0.1, 0], "radius": 0.1}}],
    "output": {"fps": 30, "frames": 6, "preview_every": 0}
  })");
  const std::string scene = shell_word(dir / "cp.json");
  const fs::path out = dir / "out";
  auto r = run_cli("run " + scene + " --out " + shell_word(out) + " --frames 3 --checkpoint-every 3 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "checkpoints" / checkpoint_file_name(3)));
  EXPECT_FALSE(fs::exists(out / "checkpoints" / checkpoint_file_name(2)));
  const fs::path half = out / "frames" / (frame_file_name(4) + ".tmp-99999");
  test::write_text(half, "ply\nformat binary_little_endian 1.0\n");
  r = run_cli("run " + scene + " --resume " + shell_word(out) + " --checkpoint-every 2 --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("resumed from the checkpoint of frame 3"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(half));
  EXPECT_TRUE(fs::exists(out / "checkpoints" / checkpoint_file_name(6)));
  r = run_cli("run " + scene + " --checkpoint-every -1 --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

std::vector<fs::path> numbered_checkpoints(const fs::path& out) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out / "checkpoints", ec)) found.push_back(e.path());
  return found;
}

using test::start_cli;

int wait_exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Waits until the run in `out` has written at least `frames` stats lines.
void wait_for_frames(const fs::path& out, std::size_t frames) {
  for (int k = 0; k < 600; ++k) {
    if (lines_of(test::read_text(out / "stats.jsonl")).size() >= frames) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  FAIL() << "the run never reached frame " << frames;
}

class CliSignal : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("cli-signal-" + std::to_string(::getpid()));
    test::write_text(dir_ / "long.json", R"({
      "solver": {"particle_spacing": 0.02},
      "emitters": [{"rate": 3000, "velocity": [0, 0.5, 0], "temperature": 600, "lifetime": 6,
                    "shape": {"type": "disc", "center": [0, 0.05, 0], "radius": 0.1}}],
      "output": {"fps": 30, "frames": 120, "preview_every": 0}
    })");
    scene_ = shell_word(dir_ / "long.json");
  }
  fs::path dir_;
  std::string scene_;
};

TEST_F(CliSignal, SigintStopsAfterTheStepWithACheckpointAndTheResumedRunMatches) {
  const fs::path whole = dir_ / "whole", cut = dir_ / "cut";
  ASSERT_EQ(run_cli("run " + scene_ + " --out " + shell_word(whole) + " --frames 40 --quiet").exit_code, 0);
  const pid_t pid = start_cli("run " + scene_ + " --out " + shell_word(cut) + " --frames 40 --quiet", dir_ / "err");
  wait_for_frames(cut, 10);
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_exit_code(pid), 130);
  const std::string err = test::read_text(dir_ / "err");
  EXPECT_NE(err.find("wisp: stopped by SIGINT at t = "), std::string::npos) << err;
  EXPECT_NE(err.find("--resume " + cut.string()), std::string::npos) << err;
  const auto r = run_cli("run " + scene_ + " --resume " + shell_word(cut) + " --frames 40 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int f = 0; f <= 40; ++f) {
    EXPECT_EQ(test::read_text(whole / "frames" / frame_file_name(f)), test::read_text(cut / "frames" / frame_file_name(f)))
        << "frame " << f;
  }
}

TEST_F(CliSignal, SigtermExitsWith143) {
  const fs::path out = dir_ / "term";
  const pid_t pid = start_cli("run " + scene_ + " --out " + shell_word(out) + " --quiet", dir_ / "err");
  wait_for_frames(out, 5);
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit_code(pid), 143);
  EXPECT_NE(test::read_text(dir_ / "err").find("stopped by SIGTERM"), std::string::npos);
  EXPECT_FALSE(numbered_checkpoints(out).empty());
}

TEST_F(CliSignal, ASecondSigintStopsAtOnceAndLeavesOnlyWholeFiles) {
  const fs::path out = dir_ / "twice";
  const pid_t pid = start_cli("run " + scene_ + " --out " + shell_word(out) + " --quiet", dir_ / "err");
  wait_for_frames(out, 5);
  ::kill(pid, SIGINT);
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_exit_code(pid), 130);
  // Every frame file there is whole, and no temporary file is left beside them.
  for (const auto& e : fs::directory_iterator(out / "frames")) {
    ASSERT_EQ(e.path().extension(), ".ply") << e.path();
    EXPECT_TRUE(read_ply(e.path().string())) << e.path();
  }
}

TEST(Cli, ADensityRunawayExitsThreeInTheStepItHappens) {
  const auto dir = test::temp_dir("cli-run-pileup");
  // A million particles a second out of one point, with nowhere to go.
  test::write_text(dir / "pileup.json", R"({"compositions": {"smoke": {"aerosol": {"loading": 0.005}}}, "solver": {"particle_spacing": 0.05},
    "emitters": [{"rate": 1e6, "shape": {"type": "point", "center": [0, 1, 0]}}],
    "output": {"frames": 3, "preview_every": 0}})");
  const auto r = run_cli("run " + shell_word(dir / "pileup.json") + " --out " + shell_word(dir / "out") + " --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_GE(lines.size(), 2u) << r.err;
  // Warned of before the run, as the likely cause, then stopped.
  EXPECT_NE(lines[0].find("/emitters/0/rate: 1e+06 particles/s"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("tighter than the particle spacing allows"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("times its rest density"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("lower its rate"), std::string::npos) << lines[1];
  // Frame 0, before any step, is written and whole.
  EXPECT_TRUE(read_ply((dir / "out" / "frames" / frame_file_name(0)).string()));
}

TEST(Cli, ANewRunIntoAnEarlierRunsFolderSaysItReplacesIt) {
  const auto dir = test::temp_dir("cli-run-replace");
  test::write_text(dir / "s.json", R"({"compositions": {"smoke": {"aerosol": {"loading": 0.005}}}, "solver": {"particle_spacing": 0.05}, "emitters": [{"rate": 100}],
                                      "output": {"frames": 2, "preview_every": 0}})");
  const std::string args = "run " + shell_word(dir / "s.json") + " --out " + shell_word(dir / "out") + " --quiet";
  auto r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_NE(lines[0].find((dir / "out").string() + " held an earlier run; this run replaces it"), std::string::npos)
      << lines[0];
}

TEST(Cli, ReachingTheParticleLimitWarnsOnceAndTheRunFinishes) {
  const auto dir = test::temp_dir("cli-run-limit");
  test::write_text(dir / "busy.json", R"({
    "compositions": {"smoke": {"aerosol": {"loading": 0.005}}}, "solver": {"particle_spacing": 0.05, "max_particles": 100},
    "emitters": [{"rate": 3000, "shape": {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.3}}],
    "output": {"fps": 30, "frames": 6, "preview_every": 0}
  })");
  const fs::path out = dir / "out";
  const auto r = run_cli("run " + shell_word(dir / "busy.json") + " --out " + shell_word(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_TRUE(starts_with(lines[0], "wisp: warning: " + (dir / "busy.json").string() + ": emission stopped at t = "))
      << lines[0];
  EXPECT_NE(lines[0].find("solver.max_particles (100)"), std::string::npos) << lines[0];
  const auto stats = lines_of(test::read_text(out / "stats.jsonl"));
  ASSERT_EQ(stats.size(), 7u);  // every frame written
  EXPECT_EQ(nlohmann::json::parse(stats.back())["particles"], 100);
}

TEST(Cli, DivergenceExitsThreeNamesTheTimeAndKeepsEarlierFrames) {
  const auto dir = test::temp_dir("cli-run-diverge");
  test::write_text(dir / "blowup.json", kDivergingScene);
  const fs::path out = dir / "out";
  const auto r = run_cli("run " + shell_word(dir / "blowup.json") + " --out " + shell_word(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_GE(lines.size(), 1u) << r.err;
  EXPECT_TRUE(starts_with(lines[0], "wisp: error: t = ")) << lines[0];
  EXPECT_NE(lines[0].find("diverged"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("lower solver.time_step"), std::string::npos) << "should suggest a fix: " << lines[0];
  // The time is that of the step that failed: after the bursts, before frame 2.
  const double t = std::stod(lines[0].substr(std::string("wisp: error: t = ").size()));
  EXPECT_GT(t, 0.05);
  EXPECT_LE(t, 2.0 / 30.0);

  ASSERT_EQ(lines.size(), 2u) << r.err;
  EXPECT_NE(lines[1].find((out / "frames").string() + " are complete"), std::string::npos) << lines[1];

  // Frames 0 and 1 were written whole, and agree with their stats; nothing after them.
  const auto stats = lines_of(test::read_text(out / "stats.jsonl"));
  ASSERT_EQ(stats.size(), 2u);
  for (int f = 0; f <= 1; ++f) {
    auto ply = read_ply((out / "frames" / frame_file_name(f)).string());
    ASSERT_TRUE(ply) << ply.error().text();
    EXPECT_EQ(ply->names.size(), 18u);  // 17, and the smoke's aerosol
    EXPECT_EQ(ply->rows, nlohmann::json::parse(stats[f])["particles"].get<std::size_t>());
  }
  // The continuous emitter's 300/s for 1/30 s.
  EXPECT_EQ(read_ply((out / "frames" / frame_file_name(1)).string())->rows, 10u);
  EXPECT_FALSE(fs::exists(out / "frames" / frame_file_name(2)));
  for (const auto& e : fs::directory_iterator(out / "frames")) {
    EXPECT_EQ(e.path().extension(), ".ply") << "a temporary file was left behind: " << e.path();
  }
}

// ---------------------------------------------------------------------------
// Deposits: a scene whose collider takes aerosol writes its deposition map a
// frame, and the stats say where the aerosol is.

TEST(Cli, ADepositingColliderWritesItsDepositionMapAndTheAerosolBalance) {
  const auto dir = test::temp_dir("cli-run-deposits");
  // Soot blown at 2 m/s against a block 0.1 m away that keeps half of what reaches it.
  test::write_text(dir / "soot.json", R"({
    "domain": {"min": [-0.4, 0, -0.3], "max": [0.4, 0.6, 0.3], "boundary": "closed"},
    "solver": {"particle_spacing": 0.02},
    "compositions": {"smoke": {"preset": "soot", "lifetime": 100}},
    "emitters": [{"shape": {"type": "disc", "center": [-0.05, 0.25, 0], "radius": 0.05, "normal": [1, 0, 0]},
                  "rate": 1500, "velocity": [2, 0, 0]}],
    "colliders": [{"shape": {"type": "box", "center": [0.15, 0.25, 0], "size": [0.1, 0.4, 0.4]}, "deposition": 0.5}],
    "output": {"fps": 30, "frames": 6, "preview_every": 0}
  })");
  const fs::path out = dir / "out";
  const auto r = run_cli("run " + shell_word(dir / "soot.json") + " --out " + shell_word(out) + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stats = lines_of(test::read_text(out / "stats.jsonl"));
  ASSERT_EQ(stats.size(), 7u);
  for (int f = 0; f <= 6; ++f) {
    SCOPED_TRACE(f);
    const nlohmann::json j = nlohmann::json::parse(stats[static_cast<std::size_t>(f)]);
    ASSERT_TRUE(j.contains("aerosol")) << j.dump();
    for (const char* key : {"emitted", "airborne", "deposited", "filtered", "retired"}) {
      EXPECT_TRUE(j["aerosol"].contains(key)) << key;
    }
    const auto& a = j["aerosol"];
    const double emitted = a["emitted"].get<double>();
    EXPECT_NEAR(a["airborne"].get<double>() + a["deposited"].get<double>() + a["filtered"].get<double>() +
                    a["retired"].get<double>(),
                emitted, 1e-4 * emitted + 1e-15);
    ASSERT_TRUE(j.contains("colliders") && j["colliders"].is_array()) << j.dump();
    ASSERT_EQ(j["colliders"].size(), 1u);
    EXPECT_TRUE(j["colliders"][0].contains("deposited"));
    EXPECT_TRUE(j["colliders"][0].contains("filtered"));
    EXPECT_EQ(j["colliders"][0]["deposited"].get<double>(), a["deposited"].get<double>());
    ASSERT_TRUE(j.contains("collision_tests")) << j.dump();
    EXPECT_TRUE(j["collision_tests"].contains("made"));
    EXPECT_TRUE(j["collision_tests"].contains("unculled"));

    // The frame's deposition map: one point per bin, on the block's surface,
    // holding what the stats say the collider took.
    const fs::path map = out / "deposits" / frame_file_name(f);
    ASSERT_TRUE(fs::is_regular_file(map)) << map;
    auto t = read_ply(map.string());
    ASSERT_TRUE(t) << t.error().text();
    EXPECT_EQ(t->names, (std::vector<std::string>{"x", "y", "z", "mass", "collider"}));
    double mass = 0;
    for (std::size_t i = 0; i < t->rows; ++i) {
      mass += t->at(i, "mass");
      EXPECT_EQ(t->at(i, "collider"), 0.0);
      // Outside the block [0.1, 0.2] x [0.05, 0.45] x [-0.2, 0.2], within a spacing of it.
      const double dx = std::max({0.1 - t->at(i, "x"), t->at(i, "x") - 0.2, 0.0});
      const double dy = std::max({0.05 - t->at(i, "y"), t->at(i, "y") - 0.45, 0.0});
      const double dz = std::max({-0.2 - t->at(i, "z"), t->at(i, "z") - 0.2, 0.0});
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      EXPECT_GT(d, 0.0) << "deposit " << i << " inside the block";
      EXPECT_LE(d, 0.02) << "deposit " << i << " off the block's surface";
    }
    EXPECT_NEAR(mass, a["deposited"].get<double>(), 1e-5 * a["deposited"].get<double>() + 1e-18);
    if (f == 0) {
      EXPECT_EQ(t->rows, 0u) << "nothing has deposited before the first step";
    }
    if (f == 6) {
      EXPECT_GT(t->rows, 10u);
      EXPECT_GT(a["deposited"].get<double>(), 0.0);
      EXPECT_GT(j["collision_tests"]["made"].get<double>(), 0.0);
      EXPECT_GT(j["collision_tests"]["unculled"].get<double>(), 0.0);
    }
  }
  EXPECT_FALSE(fs::exists(out / "deposits" / frame_file_name(7)));
}

TEST_F(CliRun, WritesNoDepositionMapWhenNoColliderTakesAerosol) {
  ASSERT_EQ(result().exit_code, 0);
  EXPECT_FALSE(fs::exists(out() / "deposits")) << "the default scene's plate neither deposits nor filters";
}

}  // namespace
}  // namespace wisp

namespace wisp {
namespace {

std::vector<std::string> file_names(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Cli, ANewRunReplacesAnEarlierOneInTheSameFolder) {
  // A longer run first, then one that diverges after two frames: what is left
  // is the second run alone, not a mix of the two.
  const auto dir = test::temp_dir("cli-replace");
  const std::string out = (dir / "out").string();
  ASSERT_EQ(test::run_cli("run " + test::source_path("scenes/default.json") + " --frames 12 --quiet --out " + out).exit_code, 0);
  ASSERT_EQ(file_names(dir / "out" / "frames").size(), 13u);
  test::write_text(dir / "blowup.json", kDivergingScene);
  const auto r = test::run_cli("run " + (dir / "blowup.json").string() + " --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(file_names(dir / "out" / "frames"), (std::vector<std::string>{"frame_00000.ply", "frame_00001.ply"}));
  EXPECT_TRUE(file_names(dir / "out" / "previews").empty()) << "the second scene writes no previews";
  EXPECT_EQ(lines_of(test::read_text(dir / "out" / "stats.jsonl")).size(), 2u);
  EXPECT_NE(test::read_text(dir / "out" / "scene.resolved.json").find("blow up"), std::string::npos);
}

}  // namespace
}  // namespace wisp
