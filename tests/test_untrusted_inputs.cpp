// What hostile or careless inputs do to wisp: scenes that would never finish,
// files that are not files (devices, FIFOs, symbolic link loops), JSON built to
// be slow, quoted input of megabytes, and the smaller traps of the same kind
// (invisible smoke, damaged frames, a burst over the particle limit). Each is
// refused, stopped or warned about with one clear line and a documented exit
// code, and none hangs: every command runs under `timeout`, whose 124 reads as
// a failure.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "support.h"
#include "wisp/estimate.h"
#include "wisp/frames.h"
#include "wisp/run.h"
#include "wisp/volume.h"
#include "wisp/world.h"

namespace wisp {
namespace {

namespace fs = std::filesystem;
using test::lines_of;
using test::shell_word;

using test::run_shell;

// `wisp ARGS` under a timeout, so that a hang fails the test instead of stalling it.
test::CliResult wisp_timed(int seconds, const std::string& args) {
  return run_shell("timeout -s KILL " + std::to_string(seconds) + " {wisp} " + args);
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void expect_one_error_line(const test::CliResult& r, const std::string& must_contain) {
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << "stderr:\n" << r.err.substr(0, 2000);
  EXPECT_EQ(lines[0].rfind("wisp: error: ", 0), 0u) << lines[0];
  EXPECT_TRUE(has(lines[0], must_contain)) << lines[0] << "\nexpected to contain: " << must_contain;
}

fs::path write_scene(const fs::path& dir, const std::string& name, const std::string& json) {
  const fs::path p = dir / name;
  test::write_text(p, json);
  return p;
}

// A small scene, `extra` spliced into its top level.
std::string small_scene(const std::string& emitter_extra, const std::string& top_extra = "") {
  return R"({"name": "hostile", "domain": {"min": [0, 0, 0], "max": [0.4, 0.4, 0.4]},
  "solver": {"particle_spacing": 0.04)" +
         std::string(top_extra.empty() ? "}" : "," + top_extra + "}") + R"(,
  "compositions": {"smoke": {"aerosol": {"loading": 0.005}}},
  "emitters": [{"composition": "smoke", "shape": {"type": "sphere", "center": [0.2, 0.1, 0.2], "radius": 0.05},
                "rate": 200)" + emitter_extra + R"(}],
  "output": {"frames": 2, "fps": 30, "preview_every": 0}})";
}

// ---------------------------------------------------------------------------
// Scenes that would never finish (item 4)

TEST(NeverFinishing, ValidateCountsStepsBeyondAnyInteger) {
  const fs::path dir = test::temp_dir("hostile-steps");
  const fs::path p = write_scene(dir, "fine.json", small_scene("", R"("time_step": {"fixed": 1e-30})"));
  const auto r = wisp_timed(20, "validate " + shell_word(p));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // 0.0667 s at 1e-30 s a step: 6.7e28 steps, which no size_t holds.
  EXPECT_FALSE(has(r.out, " 0 steps")) << r.out;
  EXPECT_TRUE(has(r.out, "6.7e+28 steps")) << r.out;
  EXPECT_TRUE(has(r.err, "--force")) << "validate says that run refuses it: " << r.err;
}

TEST(NeverFinishing, RunRefusesAFixedStepThatWouldNeverFinish) {
  const fs::path dir = test::temp_dir("hostile-fixed");
  const fs::path p = write_scene(dir, "fine.json", small_scene("", R"("time_step": {"fixed": 1e-30})"));
  const auto r = wisp_timed(20, "run " + shell_word(p) + " --quiet --out " + shell_word(dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, "time steps");
  EXPECT_TRUE(has(r.err, "solver.time_step.fixed")) << r.err;
  EXPECT_TRUE(has(r.err, "--force")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "frames")) << "refused before anything is written";
}

TEST(NeverFinishing, AnEmitterAt1e20MetresASecondHasAStepAboveZero) {
  // Its squared speed overflows a float; the step must still be finite and positive.
  const SceneDef s = test::scene_from(small_scene(R"(, "velocity": [1e20, 0, 0])"));
  const SceneEstimate e = estimate(s);
  EXPECT_GT(e.dt, 0.0);
  EXPECT_TRUE(std::isfinite(e.dt));
  EXPECT_GT(e.steps, kMaxRunSteps);
  World w(test::compiled(s));
  EXPECT_GT(w.stable_dt(), 0.0);
}

TEST(NeverFinishing, AFastEmitterOrSpinningColliderIsRefusedAndForcedRunsStopWithExit3) {
  const fs::path dir = test::temp_dir("hostile-fast");
  const std::string spinning = small_scene("") ;
  const std::string collider = R"(, "colliders": [{"shape": {"type": "box", "center": [0.2, 0.3, 0.2], "size": [0.2, 0.04, 0.2]},
      "motion": {"angular_velocity": [0, 1e30, 0]}}]})";
  const std::string with_collider = spinning.substr(0, spinning.rfind('}')) + collider;
  const std::vector<std::pair<std::string, std::string>> scenes = {
      {"emitter.json", small_scene(R"(, "velocity": [1e20, 0, 0])")},
      {"fixed.json", small_scene("", R"("time_step": {"fixed": 1e-30})")},
      {"collider.json", with_collider}};
  for (const auto& [name, json] : scenes) {
    const fs::path p = write_scene(dir, name, json);
    const auto refused = wisp_timed(20, "run " + shell_word(p) + " --quiet --out " + shell_word(dir / ("out-" + name)));
    EXPECT_EQ(refused.exit_code, 2) << name << ": " << refused.err;
    EXPECT_TRUE(has(refused.err, "time steps")) << name << ": " << refused.err;
    const auto forced =
        wisp_timed(60, "run " + shell_word(p) + " --quiet --force --out " + shell_word(dir / ("forced-" + name)));
    EXPECT_EQ(forced.exit_code, 3) << name << ": " << forced.err;
    EXPECT_TRUE(has(forced.err, "the run cannot reach frame 1")) << name << ": " << forced.err;
    EXPECT_TRUE(fs::exists(dir / ("forced-" + name) / "frames" / frame_file_name(0))) << name;
  }
}

// ---------------------------------------------------------------------------
// Files that are not files (item 5, and symbolic link loops)

TEST(NotAFile, DevicesAreRefusedAtOnce) {
  for (const char* device : {"/dev/zero", "/dev/urandom", "/dev/null"}) {
    // A limit on memory too: reading /dev/zero without end must not take the machine.
    const auto r = run_shell("ulimit -v 4000000; timeout -s KILL 10 {wisp} validate " + std::string(device));
    EXPECT_EQ(r.exit_code, 2) << device << ": " << r.err.substr(0, 500);
    expect_one_error_line(r, "is a device");
  }
}

TEST(NotAFile, AMeshThatIsADeviceIsRefused) {
  const fs::path dir = test::temp_dir("hostile-mesh-device");
  const std::string s = small_scene("");
  // Named as a mesh, so that only what it is can refuse it.
  fs::create_symlink("/dev/urandom", dir / "random.stl");
  const fs::path p = write_scene(dir, "mesh.json",
                                 s.substr(0, s.rfind('}')) +
                                     R"(, "colliders": [{"shape": {"type": "mesh", "file": "random.stl"}}]})");
  const auto r = run_shell("ulimit -v 4000000; timeout -s KILL 10 {wisp} validate " + shell_word(p));
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 500);
  expect_one_error_line(r, "random.stl: is a device");
}

TEST(NotAFile, AFifoWithoutAWriterDoesNotHang) {
  const fs::path dir = test::temp_dir("hostile-fifo");
  const fs::path fifo = dir / "scene.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto r = wisp_timed(10, "validate " + shell_word(fifo));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, fifo.string());
}

TEST(NotAFile, AFifoIsReadNoFurtherThanTheLimit) {
  const fs::path dir = test::temp_dir("hostile-fifo-endless");
  const fs::path fifo = dir / "scene.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // An endless writer: the reader stops one byte past 16 MB.
  const auto r = run_shell("(timeout 20 cat /dev/zero >" + shell_word(fifo) +
                       " 2>/dev/null &); ulimit -v 4000000; timeout -s KILL 10 {wisp} validate " + shell_word(fifo));
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 500);
  expect_one_error_line(r, "holds more than 16 MB");
}

TEST(NotAFile, AScenePipedThroughAFifoStillLoads) {
  const fs::path dir = test::temp_dir("hostile-fifo-scene");
  const fs::path fifo = dir / "scene.json", real = write_scene(dir, "real.json", small_scene(""));
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto r = run_shell("(timeout 20 cat " + shell_word(real) + " >" + shell_word(fifo) +
                       " &); timeout -s KILL 10 {wisp} validate " + shell_word(fifo));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "valid scene \"hostile\"")) << r.out;
}

TEST(NotAFile, ASymbolicLinkLoopIsNamedAsOne) {
  const fs::path dir = test::temp_dir("hostile-loop");
  fs::create_symlink(dir / "b.json", dir / "a.json");
  fs::create_symlink(dir / "a.json", dir / "b.json");
  const auto r = wisp_timed(10, "validate " + shell_word(dir / "a.json"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, "loop of symbolic links");
  fs::create_symlink(dir / "gone.json", dir / "dangling.json");
  const auto d = wisp_timed(10, "validate " + shell_word(dir / "dangling.json"));
  EXPECT_EQ(d.exit_code, 2) << d.err;
  expect_one_error_line(d, "symbolic link to a file that does not exist");
}

// ---------------------------------------------------------------------------
// JSON built to be slow, and quoted input of megabytes (item 6)

std::string object_of_keys(std::size_t n) {
  std::string s = R"({"solver": {"particle_spacing": 0.04}, "x": {)";
  s.reserve(n * 12);
  for (std::size_t k = 0; k < n; ++k) s += (k ? ",\"k" : "\"k") + std::to_string(k) + "\":0";
  return s + "}}";
}

TEST(SlowJson, AnObjectOfAMillionKeysIsRefusedAtItsLimit) {
  const fs::path dir = test::temp_dir("hostile-keys");
  const fs::path p = write_scene(dir, "keys.json", object_of_keys(1200000));  // about 14 MB
  ASSERT_LT(fs::file_size(p), std::uintmax_t{16} << 20);
  // Quadratic, this took most of an hour; linear, it is a fraction of a second.
  const auto r = wisp_timed(30, "validate " + shell_word(p));
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 500);
  expect_one_error_line(r, "/x/k10000: an object of more than 10000 entries");
}

TEST(SlowJson, ADuplicateKeyAmongThousandsIsStillFound) {
  std::string s = object_of_keys(9000);
  s.insert(s.size() - 2, ",\"k4321\":1");
  auto e = parse_scene(s, "dup.json");
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().where, "dup.json: /x/k4321");
  EXPECT_EQ(e.error().message, "duplicate key \"k4321\"");
  // Below the limit, keys are read (and the unknown one named).
  auto ok = parse_scene(object_of_keys(9000), "many.json");
  ASSERT_FALSE(ok);
  EXPECT_EQ(ok.error().where, "many.json: /x");
}

TEST(SlowJson, AHugeKeyOrNameIsCutInTheErrorLine) {
  const fs::path dir = test::temp_dir("hostile-long");
  const std::string huge(15u << 20, 'q'), half(7u << 20, 'q');
  const std::vector<std::pair<std::string, std::string>> scenes = {
      {"key.json", R"({"solver": {"particle_spacing": 0.04}, ")" + huge + R"(": 1})"},
      {"name.json", R"({"solver": {"particle_spacing": 0.04}, "compositions": {"smoke": {}},
         "emitters": [{"composition": ")" + huge + R"(", "shape": {"type": "point"}}]})"},
      {"dup.json", R"({"solver": {"particle_spacing": 0.04}, ")" + half + R"(": 1, ")" + half + R"(": 2})"}};
  for (const auto& [name, json] : scenes) {
    const fs::path p = write_scene(dir, name, json);
    const auto r = wisp_timed(30, "validate " + shell_word(p));
    EXPECT_EQ(r.exit_code, 2) << name;
    EXPECT_LT(r.err.size(), 1500u) << name << ": the error line is " << r.err.size() << " bytes";
    const std::string cut = name == "dup.json" ? "qqqq... (7340032 bytes)" : "qqqq... (15728640 bytes)";
    EXPECT_TRUE(has(r.err, cut)) << name << ": " << r.err.substr(0, 1500);
  }
}

// ---------------------------------------------------------------------------
// The memory guard (the smaller ones)

TEST(MemoryGuard, CountsNoMoreParticlesThanMaxParticles) {
  std::string json = small_scene(R"(, "lifetime": 100)", R"("max_particles": 500)");
  json.replace(json.find(R"("rate": 200)"), 11, R"("rate": 1e9)");
  const SceneDef s = test::scene_from(json);
  EXPECT_LE(estimate(s).peak_particles, 500u);
  EXPECT_LT(estimate(s).memory_bytes, std::size_t{1} << 30);
}

TEST(MemoryGuard, CountsThePreviewAndRenderImages) {
  std::string s = small_scene("");
  s.replace(s.find(R"("preview_every": 0)"), 18, R"("preview_every": 1, "preview_size": [8192, 8192])");
  const SceneEstimate big = estimate(test::scene_from(s));
  // A float RGB image of 8192 x 8192 alone is 805 MB.
  EXPECT_GT(big.memory_bytes, std::size_t{8192} * 8192 * 12);
}

// ---------------------------------------------------------------------------
// A burst over solver.max_particles (the smaller ones)

TEST(BurstOverTheLimit, TakesAnEvenSubsetOfItsShapeAndCountsRight) {
  const SceneDef s = test::scene_from(R"({"domain": {"min": [0, 0, 0], "max": [1, 1, 1]},
    "solver": {"particle_spacing": 0.02, "max_particles": 1000},
    "compositions": {"smoke": {"aerosol": {"loading": 0.005}}},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0.5, 0.5, 0.5], "size": [0.4, 0.4, 0.4]}}]})");
  World w(test::compiled(s));
  ASSERT_FALSE(w.step(w.stable_dt()));
  const Particles& P = w.particles();
  ASSERT_EQ(P.size(), 1000u);
  // Spread through the whole box on every axis, centred on it.
  for (AttrId a : {P.core().x, P.core().y, P.core().z}) {
    const auto v = P.f32(a);
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    double mean = 0;
    for (float f : v) mean += f;
    mean /= static_cast<double>(v.size());
    EXPECT_LT(*lo, 0.4f);
    EXPECT_GT(*hi, 0.6f);
    EXPECT_NEAR(mean, 0.5, 0.03);
  }
  const auto warnings = w.take_warnings();
  ASSERT_EQ(warnings.size(), 1u);
  // 20^3 = 8000 lattice points, 0 alive, 1000 taken.
  EXPECT_TRUE(has(warnings[0], "with 8000 particles, and 0 were alive")) << warnings[0];
  EXPECT_TRUE(has(warnings[0], "only 1000 fit")) << warnings[0];
}

// ---------------------------------------------------------------------------
// Invisible smoke (the smaller ones)

TEST(InvisibleSmoke, ValidateAndRunNameTheCompositionAndTheKey) {
  const fs::path dir = test::temp_dir("hostile-invisible");
  std::string s = small_scene("");
  s.replace(s.find(R"({"aerosol": {"loading": 0.005}})"), 31, R"({"color": [1, 0, 0]})");
  const fs::path p = write_scene(dir, "clear.json", s);
  const std::string says = "/compositions/smoke/aerosol/loading: composition \"smoke\" carries no aerosol";
  const auto v = wisp_timed(20, "validate " + shell_word(p));
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_TRUE(has(v.err, says)) << v.err;
  const auto r = wisp_timed(60, "run " + shell_word(p) + " --quiet --out " + shell_word(dir / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.err, says)) << r.err;
  // Render and export see only empty frames, and say so.
  const auto render = wisp_timed(60, "render " + shell_word(dir / "out") + " --size 32x24 --quiet");
  EXPECT_EQ(render.exit_code, 0) << render.err;
  EXPECT_TRUE(has(render.err, "no frame shows any aerosol")) << render.err;
  const auto exported = wisp_timed(60, "export " + shell_word(dir / "out") + " --format vdb");
  EXPECT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_TRUE(has(exported.err, "no frame shows any aerosol")) << exported.err;
}

// ---------------------------------------------------------------------------
// The VDB grid's bounds (the smaller ones)

TEST(VdbBounds, FollowTheVisibleAerosolNotAStrayParticle) {
  const SceneDef s = test::scene_from(R"({"domain": {"min": [0, 0, 0], "max": [1, 3, 1]},
    "solver": {"particle_spacing": 0.04},
    "compositions": {"smoke": {"aerosol": {"loading": 0.005}}},
    "emitters": [{"mode": "burst", "shape": {"type": "box", "center": [0.5, 0.5, 0.5], "size": [0.2, 0.2, 0.2]}}]})");
  World w(test::compiled(s));
  Particles P = w.particles();
  const std::size_t n = P.size();
  ASSERT_GT(n, 10u);
  // One stray particle of clear air near the top of the domain.
  P.resize(n + 1);
  P.f32(P.core().x)[n] = 0.5f;
  P.f32(P.core().y)[n] = 2.9f;
  P.f32(P.core().z)[n] = 0.5f;
  P.f32(P.core().density)[n] = P.f32(P.core().density)[0];
  P.f32(P.find("mass"))[n] = P.f32(P.find("mass"))[0];
  const AttrId aerosol = P.find("aerosol_smoke");
  ASSERT_LT(aerosol, P.attributes().size());
  P.f32(aerosol)[n] = 0;
  const VolumeGrid g = splat(P, s, {});
  // The burst spans 0.4 to 0.6 m; with the kernel's support about 0.3 m, never 2.5.
  EXPECT_LT(static_cast<float>(g.ny) * g.voxel, 0.6f) << g.ny << " voxels of " << g.voxel << " m";
}

// ---------------------------------------------------------------------------
// Damaged frames for render and export (the smaller ones)

TEST(DamagedFrame, RenderAndExportExit2WithTheErrorOnALineOfItsOwn) {
  const fs::path dir = test::temp_dir("hostile-damaged-ply");
  const fs::path p = write_scene(dir, "s.json", small_scene(""));
  ASSERT_EQ(wisp_timed(60, "run " + shell_word(p) + " --quiet --out " + shell_word(dir / "out")).exit_code, 0);
  const fs::path frame = dir / "out" / "frames" / frame_file_name(2);
  fs::resize_file(frame, fs::file_size(frame) - 7);
  const auto render = wisp_timed(60, "render " + shell_word(dir / "out") + " --size 32x24 --quiet");
  EXPECT_EQ(render.exit_code, 2) << render.err;
  EXPECT_TRUE(has(render.err, "damaged frame file")) << render.err;
  const auto exported = wisp_timed(60, "export " + shell_word(dir / "out") + " --format vtk");
  EXPECT_EQ(exported.exit_code, 2) << exported.err;
  // stderr is a file here: each line whole, the error one of its own.
  const auto lines = lines_of(exported.err);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("wisp: error: ", 0), 0u) << exported.err;
  EXPECT_EQ(exported.err.find('\r'), std::string::npos) << exported.err;
}

// ---------------------------------------------------------------------------
// A binary STL whose count is 0 (the smaller ones)

TEST(Stl, ACountOfZeroWithTrianglesAfterItIsNotCutShort) {
  const fs::path dir = test::temp_dir("hostile-stl0");
  std::string stl(80, ' ');
  const uint32_t zero = 0;
  stl.append(reinterpret_cast<const char*>(&zero), 4);
  const float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (int t = 0; t < 4; ++t) {
    stl.append(reinterpret_cast<const char*>(tri), sizeof tri);
    stl.append(2, '\0');
  }
  test::write_text(dir / "m.stl", stl);
  const std::string s = small_scene("");
  const fs::path p = write_scene(dir, "s.json",
                                 s.substr(0, s.rfind('}')) +
                                     R"(, "colliders": [{"shape": {"type": "mesh", "file": "m.stl"}}]})");
  const auto r = wisp_timed(20, "validate " + shell_word(p));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(has(r.err, "cut short")) << r.err;
  expect_one_error_line(r, "200 bytes follow that the count leaves out");
}

}  // namespace
}  // namespace wisp
