// Checkpoints and resume: a run continued from a checkpoint writes the same
// bytes as one that was never interrupted, at any point and any thread
// count; damaged checkpoints are passed over, foreign ones refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support.h"
#include "wisp/io.h"
#include "wisp/run.h"
#include "wisp/world.h"

namespace wisp {
namespace {

namespace fs = std::filesystem;

SceneDef scene_with_checkpoints(const std::string& path, int every,
                                PressureSolver solver = PressureSolver::wcsph) {
  auto s = load_scene_file(test::source_path(path));
  EXPECT_TRUE(s) << s.error().text();
  SceneDef scene = s ? *s : SceneDef{};
  if (solver == PressureSolver::dfsph) scene.solver.pressure_solver = solver;
  scene.output.checkpoint_every = every;
  scene.output.preview_every = 0;
  return scene;
}

Expected<RunSummary> run(const SceneDef& scene, const fs::path& dir, int frames, int threads, bool resume = false) {
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.frames = frames;
  opt.threads = threads;
  opt.resume = resume;
  return run_scene(test::compiled(scene), opt);
}

void expect_same_frames(const fs::path& a, const fs::path& b, int frames) {
  for (int f = 0; f <= frames; ++f) {
    const std::string x = test::read_text(a / "frames" / frame_file_name(f));
    ASSERT_FALSE(x.empty()) << "frame " << f;
    EXPECT_EQ(x, test::read_text(b / "frames" / frame_file_name(f))) << "frame " << f << " differs";
  }
}

// Runs `frames` frames whole, then the same run cut short at each of `stops`
// and resumed on another thread count: every frame matches.
// The dfsph solves' figures of each stats.jsonl line (empty objects for WCSPH).
std::vector<nlohmann::json> solver_stats(const fs::path& dir) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(test::read_text(dir / "stats.jsonl"));
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    nlohmann::json kept = nlohmann::json::object();
    for (const auto& [key, value] : j.items()) {
      if (key.starts_with("dfsph_")) kept[key] = value;
    }
    lines.push_back(std::move(kept));
  }
  return lines;
}

void expect_resume_matches(const std::string& path, int frames, int every, std::initializer_list<int> stops,
                           const std::string& tag, PressureSolver solver = PressureSolver::wcsph) {
  const SceneDef scene = scene_with_checkpoints(path, every, solver);
  const fs::path whole = test::temp_dir(tag + "-whole");
  ASSERT_TRUE(run(scene, whole, frames, 1));
  for (int stop : stops) {
    for (int threads : {1, 2}) {
      const fs::path cut = test::temp_dir(tag + "-cut" + std::to_string(stop) + "-t" + std::to_string(threads));
      ASSERT_TRUE(run(scene, cut, stop, threads));
      auto r = run(scene, cut, frames, 3 - threads, true);
      ASSERT_TRUE(r) << r.error().text();
      EXPECT_EQ(r->resumed_from, stop / every * every);
      expect_same_frames(whole, cut, frames);
      // stats.jsonl has one line per frame, in order, after the resume too.
      const std::string stats = test::read_text(cut / "stats.jsonl");
      EXPECT_EQ(std::count(stats.begin(), stats.end(), '\n'), frames + 1);
      EXPECT_EQ(solver_stats(whole), solver_stats(cut));
    }
  }
}

TEST(Checkpoint, ResumedRunsWriteTheFramesOfAnUninterruptedOne) {
  expect_resume_matches("scenes/default.json", 14, 3, {4, 7, 12}, "cp-default");
}

TEST(Checkpoint, ResumeKeepsTheDfsphWarmStartAndSolverFigures) {
  // The solves start from each particle's stiffness of the step before
  // (kappa_divergence, kappa_density), and stats.jsonl reports each frame's
  // iterations: both must come back from the checkpoint for the frames and
  // the stats to match.
  expect_resume_matches("scenes/default.json", 8, 3, {4, 7}, "cp-dfsph", PressureSolver::dfsph);
}

TEST(Checkpoint, ResumeKeepsTheMixtureEntrainmentAndCondensation) {
  expect_resume_matches("scenes/kettle_steam.json", 10, 4, {5, 9}, "cp-steam");
}

TEST(Checkpoint, ADamagedCheckpointIsPassedOverForTheOneBefore) {
  const SceneDef scene = scene_with_checkpoints("scenes/default.json", 3);
  const fs::path whole = test::temp_dir("cp-damaged-whole"), cut = test::temp_dir("cp-damaged-cut");
  ASSERT_TRUE(run(scene, whole, 12, 2));
  ASSERT_TRUE(run(scene, cut, 7, 2));  // checkpoints at 3 and 6
  const fs::path newest = cut / "checkpoints" / checkpoint_file_name(6);
  {
    std::fstream f(newest, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x5a');  // one byte of the state changed: the checksum catches it
  }
  auto r = run(scene, cut, 12, 2, true);
  ASSERT_TRUE(r) << r.error().text();
  EXPECT_EQ(r->resumed_from, 3);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("checksum"), std::string::npos) << r->warnings[0];
  EXPECT_NE(r->warnings[0].find(newest.string()), std::string::npos) << r->warnings[0];
  expect_same_frames(whole, cut, 12);

  // Cut short, as a kill while writing would leave it without the rename.
  ASSERT_TRUE(run(scene, cut, 7, 2));
  fs::resize_file(newest, fs::file_size(newest) / 2);
  r = run(scene, cut, 12, 2, true);
  ASSERT_TRUE(r) << r.error().text();
  EXPECT_EQ(r->resumed_from, 3);
  expect_same_frames(whole, cut, 12);
}

TEST(Checkpoint, ACheckpointOfAnotherSceneOrVersionIsRefused) {
  SceneDef scene = scene_with_checkpoints("scenes/default.json", 2);
  const fs::path dir = test::temp_dir("cp-foreign");
  ASSERT_TRUE(run(scene, dir, 4, 2));
  SceneDef other = scene;
  other.solver.viscosity *= 2;
  auto r = run(other, dir, 6, 2, true);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, Error::Kind::invalid_input);
  EXPECT_NE(r.error().where.find(checkpoint_file_name(4)), std::string::npos) << r.error().text();
  EXPECT_NE(r.error().message.find("different scene"), std::string::npos) << r.error().text();

  // More frames are the same scene: a run may go further than it first meant to.
  ASSERT_TRUE(run(scene, dir, 8, 2, true));

  // Format version 7, whole: its checksum made for the header it has.
  const fs::path newest = dir / "checkpoints" / checkpoint_file_name(8);
  std::string bytes = test::read_text(newest);
  bytes[8] = '\x07';
  const uint64_t sum = checkpoint_checksum(bytes);
  bytes.replace(32, 8, reinterpret_cast<const char*>(&sum), 8);
  test::write_text(newest, bytes);
  r = run(scene, dir, 10, 2, true);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("format version 7"), std::string::npos) << r.error().text();
}

// Version 3 holds the same state under an FNV-1a checksum: a run an older
// wisp checkpointed resumes, and goes on as it would have.
TEST(Checkpoint, AVersionThreeCheckpointStillResumes) {
  const SceneDef scene = scene_with_checkpoints("scenes/default.json", 2);
  const fs::path whole = test::temp_dir("cp-v3-whole"), dir = test::temp_dir("cp-v3");
  ASSERT_TRUE(run(scene, whole, 6, 2));
  ASSERT_TRUE(run(scene, dir, 4, 2));
  const fs::path newest = dir / "checkpoints" / checkpoint_file_name(4);
  std::string bytes = test::read_text(newest);
  const uint64_t crc = checkpoint_checksum(bytes);
  bytes[8] = '\x03';
  const uint64_t fnv = checkpoint_checksum(bytes);
  EXPECT_NE(crc, fnv) << "the two versions' checksums are the same function";
  bytes.replace(32, 8, reinterpret_cast<const char*>(&fnv), 8);
  test::write_text(newest, bytes);
  auto r = run(scene, dir, 6, 2, true);
  ASSERT_TRUE(r) << r.error().text();
  EXPECT_EQ(r->resumed_from, 4);
  EXPECT_TRUE(r->warnings.empty()) << r->warnings[0];
  expect_same_frames(whole, dir, 6);
  // The same bytes under a CRC where version 3 wants FNV-1a are damage.
  bytes.replace(32, 8, reinterpret_cast<const char*>(&crc), 8);
  EXPECT_FALSE(decode_checkpoint(bytes, scene_fingerprint(scene), "c.wisp"));
}

// Every byte of a checkpoint is under its checksum, the header's too: one
// flipped byte anywhere reads as damage (passed over for an older one), never
// as another frame to resume from or another scene to refuse.
TEST(Checkpoint, AFlippedByteAnywhereIsDamage) {
  const SceneDef scene = scene_with_checkpoints("scenes/default.json", 1);
  World world(test::compiled(scene));
  ASSERT_FALSE(world.step(world.stable_dt()));
  const uint64_t fp = scene_fingerprint(scene);
  const std::string good = encode_checkpoint(5, fp, world.save_state());
  ASSERT_TRUE(decode_checkpoint(good, fp, "c.wisp"));
  EXPECT_EQ(decode_checkpoint(good, fp, "c.wisp")->frame, 5);
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < 64; ++k) at.push_back(k);  // the header and the state's start
  for (std::size_t k = 64; k < good.size(); k += 97) at.push_back(k);
  at.push_back(good.size() - 1);
  for (std::size_t k : at) {
    for (int bit : {0x01, 0x80}) {
      std::string bad = good;
      bad[k] = static_cast<char>(bad[k] ^ bit);
      auto cp = decode_checkpoint(bad, fp, "c.wisp");
      ASSERT_FALSE(cp) << "byte " << k << " bit " << int(bit) << " passed";
      EXPECT_EQ(cp.error().kind, Error::Kind::io) << "byte " << k << ": " << cp.error().text();
    }
  }
  // A whole checkpoint of another scene is still another scene.
  auto foreign = decode_checkpoint(good, fp + 1, "c.wisp");
  ASSERT_FALSE(foreign);
  EXPECT_EQ(foreign.error().kind, Error::Kind::invalid_input);
  EXPECT_NE(foreign.error().message.find("different scene"), std::string::npos);
}

TEST(Checkpoint, AFlippedFrameOrFingerprintByteFallsBackToTheCheckpointBefore) {
  const SceneDef scene = scene_with_checkpoints("scenes/default.json", 3);
  const fs::path whole = test::temp_dir("cp-header-whole");
  ASSERT_TRUE(run(scene, whole, 10, 2));
  // Frame field (byte 12) and scene fingerprint (byte 16).
  for (std::size_t at : {std::size_t{12}, std::size_t{13}, std::size_t{16}, std::size_t{23}}) {
    const fs::path cut = test::temp_dir("cp-header-cut" + std::to_string(at));
    ASSERT_TRUE(run(scene, cut, 7, 2));  // checkpoints at 3 and 6
    const fs::path newest = cut / "checkpoints" / checkpoint_file_name(6);
    std::string bytes = test::read_text(newest);
    bytes[at] = static_cast<char>(bytes[at] ^ 0x04);
    test::write_text(newest, bytes);
    auto r = run(scene, cut, 10, 2, true);
    ASSERT_TRUE(r) << "byte " << at << ": " << r.error().text();
    EXPECT_EQ(r->resumed_from, 3) << "byte " << at;
    ASSERT_EQ(r->warnings.size(), 1u) << "byte " << at;
    EXPECT_NE(r->warnings[0].find("damaged"), std::string::npos) << r->warnings[0];
    expect_same_frames(whole, cut, 10);
    const std::string stats = test::read_text(cut / "stats.jsonl");
    EXPECT_EQ(std::count(stats.begin(), stats.end(), '\n'), 11) << "byte " << at;
  }
}

TEST(Checkpoint, AFolderWithoutCheckpointsCannotBeResumed) {
  const SceneDef scene = scene_with_checkpoints("scenes/default.json", 0);
  const fs::path dir = test::temp_dir("cp-none");
  ASSERT_TRUE(run(scene, dir, 2, 2));
  EXPECT_FALSE(fs::exists(dir / "checkpoints"));
  auto r = run(scene, dir, 4, 2, true);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("no whole checkpoint"), std::string::npos) << r.error().text();
}

// A checkpoint with a correct checksum may still hold what no run wrote (made
// by hand, or by a tool). Each such state is refused before any step trusts it.
TEST(Checkpoint, AStateNoRunCouldHaveWrittenIsRefused) {
  const SceneDef scene = scene_with_checkpoints("scenes/smoke_through_fog.json", 1);
  World world(test::compiled(scene));
  ASSERT_FALSE(world.step(world.stable_dt()));
  const std::string good = world.save_state();
  const Particles& P = world.particles();
  ASSERT_GT(P.size(), 10u);
  // Each column follows its name (a 4-byte length, the name) and a type byte.
  auto column = [&](const std::string& name) {
    const uint32_t len = static_cast<uint32_t>(name.size());
    std::string tag(reinterpret_cast<const char*>(&len), 4);
    tag += name;
    const auto at = good.find(tag);
    EXPECT_NE(at, std::string::npos) << name;
    return at + tag.size() + 1;
  };
  const auto at_x = column("x"), at_vy = column("vy");

  auto refused = [&](std::string bytes, const char* says) {
    World w(test::compiled(scene));
    Status s = w.load_state(bytes);
    ASSERT_TRUE(s) << says;
    EXPECT_NE(s->message.find(says), std::string::npos) << s->message;
  };
  std::string outside = good;
  const float far = 1e6f;
  outside.replace(at_x, 4, reinterpret_cast<const char*>(&far), 4);
  refused(outside, "outside the domain");

  std::string nan = good;
  const float q = std::numeric_limits<float>::quiet_NaN();
  nan.replace(at_x, 4, reinterpret_cast<const char*>(&q), 4);
  refused(nan, "outside the domain");
  std::string nan_v = good;
  nan_v.replace(at_vy, 4, reinterpret_cast<const char*>(&q), 4);
  refused(nan_v, "vy is not finite");

  // The particle count sits just before the attribute count; a huge one must
  // not be allocated.
  const auto n = static_cast<uint64_t>(P.size());
  const auto attrs = static_cast<uint32_t>(P.attributes().size());
  const auto at_n = good.find(std::string(reinterpret_cast<const char*>(&n), 8) +
                              std::string(reinterpret_cast<const char*>(&attrs), 4));
  ASSERT_NE(at_n, std::string::npos);
  std::string huge = good;
  const uint64_t many = uint64_t{1} << 60;
  huge.replace(at_n, 8, reinterpret_cast<const char*>(&many), 8);
  refused(huge, "ends early");

  World fine(test::compiled(scene));
  EXPECT_FALSE(fine.load_state(good));
  EXPECT_EQ(fine.particles().size(), P.size());
}

// A continuous emitter keeps the fraction of a particle it still owes; a state
// that says it owes more (or less than none) is refused, since the next step
// would ask for that many particles at once.
TEST(Checkpoint, AnEmitterOwingAWholeParticleOrMoreIsRefused) {
  const SceneDef scene = test::scene_from(R"({
    "domain": {"min": [0, 0, 0], "max": [0.2, 0.2, 0.2], "boundary": "closed"},
    "solver": {"particle_spacing": 0.02},
    "compositions": {"fog": {"preset": "dry_ice_fog"}},
    "emitters": [{"composition": "fog", "rate": 333,
                  "shape": {"type": "sphere", "center": [0.1, 0.15, 0.1], "radius": 0.02}}]
  })");
  World world(test::compiled(scene));
  const double dt = world.stable_dt();
  ASSERT_FALSE(world.step(dt));
  // What emit() leaves owed after one step from t = 0, the same arithmetic.
  double owed = 333.0 * dt;
  owed -= std::floor(owed);
  ASSERT_GT(owed, 0.0);
  const std::string good = world.save_state();
  const auto at = good.find(std::string(reinterpret_cast<const char*>(&owed), 8));
  ASSERT_NE(at, std::string::npos);
  for (const double bad : {1.0, 1e300, -0.5}) {
    std::string bytes = good;
    bytes.replace(at, 8, reinterpret_cast<const char*>(&bad), 8);
    World w(test::compiled(scene));
    const Status s = w.load_state(bytes);
    ASSERT_TRUE(s) << bad;
    EXPECT_NE(s->message.find("owes a fraction of a particle"), std::string::npos) << s->message;
  }
  World fine(test::compiled(scene));
  EXPECT_FALSE(fine.load_state(good));
}

// A disk that fills during a run: the run stops before the frame that would
// not fit, with every file whole and a checkpoint to continue from, and
// continues byte-identically once there is room again.
TEST(Checkpoint, ARunStopsBeforeTheDiskIsFullAndResumesWhenThereIsRoom) {
  const SceneDef scene = scene_with_checkpoints("scenes/default.json", 2);
  const fs::path whole = test::temp_dir("disk-whole"), cut = test::temp_dir("disk-cut");
  ASSERT_TRUE(run(scene, whole, 8, 2));

  RunOptions opt;
  opt.out_dir = cut.string();
  opt.frames = 8;
  int asked = 0;
  // Plenty of room for frames 1 to 4, then a few hundred bytes.
  opt.free_disk = [&](const std::string& path) -> std::size_t {
    EXPECT_EQ(path, cut.string());
    return ++asked <= 4 ? std::size_t{1} << 40 : 300;
  };
  auto r = run_scene(test::compiled(scene), opt);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, Error::Kind::io);
  EXPECT_EQ(r.error().where, cut.string());
  EXPECT_NE(r.error().message.find("the disk is nearly full: 0.0 MB free, and frame 5 needs about"), std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("continue with --resume"), std::string::npos);
  EXPECT_FALSE(fs::exists(cut / "frames" / frame_file_name(5)));
  for (int f = 0; f <= 4; ++f) EXPECT_TRUE(read_ply((cut / "frames" / frame_file_name(f)).string())) << f;

  auto resumed = run(scene, cut, 8, 1, true);
  ASSERT_TRUE(resumed) << resumed.error().text();
  EXPECT_EQ(resumed->resumed_from, 4);
  expect_same_frames(whole, cut, 8);
}

}  // namespace
}  // namespace wisp
