// The folder a run writes into: wisp replaces only what it wrote there (its
// marker, .wisp-run, lists it), one writer at a time holds the folder's lock,
// and a resume never goes on silently past what it cannot make again.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_process.h"
#include "support.h"
#include "wisp/folder_lock.h"
#include "wisp/io.h"
#include "wisp/run.h"
#include "wisp/run_folder.h"

namespace wisp {
namespace {

namespace fs = std::filesystem;
using test::lines_of;
using test::read_text;
using test::run_cli;
using test::shell_word;
using test::write_text;

// One error, as one line beginning "wisp: error: " and holding each of `says`.
void expect_one_error_line(const test::CliResult& r, const std::vector<std::string>& says) {
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << "stderr:\n" << r.err;
  EXPECT_EQ(lines[0].rfind("wisp: error: ", 0), 0u) << lines[0];
  for (const auto& s : says) EXPECT_NE(lines[0].find(s), std::string::npos) << lines[0] << "\nexpected: " << s;
}

class RunFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("run-folder-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    write_text(dir_ / "s.json", test::short_scene());
    scene_ = shell_word(dir_ / "s.json");
  }
  test::CliResult run(const fs::path& out, const std::string& more = "") {
    return run_cli("run " + scene_ + " --out " + shell_word(out) + " --quiet --threads 2 " + more);
  }
  test::CliResult resume(const fs::path& out, const std::string& more = "") {
    return run_cli("run " + scene_ + " --resume " + shell_word(out) + " --quiet --threads 2 " + more);
  }
  fs::path dir_;
  std::string scene_;
};

// ---------------------------------------------------------------------------
// Only what wisp wrote is ever removed

TEST_F(RunFolder, AFolderHoldingSomeoneElsesFilesIsRefusedAndLeftAsItWas) {
  const fs::path home = dir_ / "home";
  fs::create_directories(home / "photos");
  fs::create_directories(home / "render");
  fs::create_directories(home / "checkpoints");
  write_text(home / "notes.txt", "mine");
  write_text(home / "photos" / "cat.jpg", "meow");
  write_text(home / "render" / "frame_00000.png", "my own render");
  write_text(home / "checkpoints" / "keep.txt", "mine too");
  const auto r = run(home);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {home.string(), "holds what wisp did not write", "notes.txt", "photos/", "render/",
                            "checkpoints/", "--force"});
  EXPECT_EQ(read_text(home / "notes.txt"), "mine");
  EXPECT_EQ(read_text(home / "photos" / "cat.jpg"), "meow");
  EXPECT_EQ(read_text(home / "render" / "frame_00000.png"), "my own render");
  EXPECT_EQ(read_text(home / "checkpoints" / "keep.txt"), "mine too");
  EXPECT_FALSE(fs::exists(home / "frames"));
  EXPECT_FALSE(fs::exists(home / ".wisp-run"));
  EXPECT_FALSE(fs::exists(home / ".wisp-lock")) << "a refused run writes nothing there";
}

TEST_F(RunFolder, DotIsSomeonesFolderToo) {
  const fs::path work = dir_ / "work";
  fs::create_directories(work / "vtk");
  write_text(work / "vtk" / "model.vtp", "a person's model");
  const auto r = run(work / ".");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {"vtk/"});
  EXPECT_EQ(read_text(work / "vtk" / "model.vtp"), "a person's model");
}

TEST_F(RunFolder, ForceWritesBesideSomeoneElsesFilesAndTouchesNone) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out / "photos");
  write_text(out / "notes.txt", "mine");
  write_text(out / "photos" / "cat.jpg", "meow");
  ASSERT_EQ(run(out, "--force").exit_code, 0);
  EXPECT_TRUE(fs::exists(out / "frames" / frame_file_name(6)));
  // Files put into wisp's own folders afterwards are someone's as well.
  write_text(out / "checkpoints" / "keep.txt", "mine too");
  write_text(out / "frames" / "README", "what these frames are");
  auto r = run(out, "--frames 2 --checkpoint-every 0");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {"checkpoints/keep.txt", "frames/README", "notes.txt", "photos/"});
  r = run(out, "--frames 2 --checkpoint-every 0 --force");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(out / "notes.txt"), "mine");
  EXPECT_EQ(read_text(out / "photos" / "cat.jpg"), "meow");
  EXPECT_EQ(read_text(out / "checkpoints" / "keep.txt"), "mine too");
  EXPECT_EQ(read_text(out / "frames" / "README"), "what these frames are");
  // And what wisp wrote before is replaced as always.
  EXPECT_FALSE(fs::exists(out / "frames" / frame_file_name(3)));
  EXPECT_FALSE(fs::exists(out / "checkpoints" / checkpoint_file_name(6)));
  EXPECT_EQ(lines_of(read_text(out / "stats.jsonl")).size(), 3u);
}

TEST_F(RunFolder, EvenForceDoesNotWriteIntoSomeonesFolderOfTheSameName) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out / "render");
  write_text(out / "render" / "frame_00000.png", "my own render");
  write_text(out / "stats.jsonl", "my own stats\n");
  const auto r = run(out, "--force");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {"render/", "stats.jsonl", "even --force does not touch them"});
  EXPECT_EQ(read_text(out / "render" / "frame_00000.png"), "my own render");
  EXPECT_EQ(read_text(out / "stats.jsonl"), "my own stats\n");
}

TEST_F(RunFolder, AnEmptyFolderAndAnEarlierRunsFolderAreWrittenInto) {
  const fs::path out = dir_ / "empty";
  // Empty folders hold nothing to lose, but one wisp did not make stays.
  fs::create_directories(out / "vdb");
  ASSERT_EQ(run(out).exit_code, 0);
  EXPECT_TRUE(fs::is_directory(out / "vdb"));
  const std::string marker = read_text(out / ".wisp-run");
  for (const char* e : {"stats.jsonl", "scene.resolved.json", "frames/", "checkpoints/"}) {
    EXPECT_NE(marker.find(std::string("\n") + e + "\n"), std::string::npos) << e << " not in:\n" << marker;
  }
  const auto r = run(out, "--frames 3");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("held an earlier run; this run replaces it"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "frames" / frame_file_name(4)));
}

TEST_F(RunFolder, AFolderAnEarlierWispLeftWithoutAMarkerIsNamedAsSuch) {
  const fs::path out = dir_ / "old";
  ASSERT_EQ(run(out).exit_code, 0);
  fs::remove(out / ".wisp-run");
  const auto r = run(out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {"stats.jsonl", "a run of an earlier wisp"});
  EXPECT_TRUE(fs::exists(out / "frames" / frame_file_name(6)));
}

// What wisp export and wisp render add to a run's folder is wisp's too: the
// next run into the folder replaces it rather than refusing the folder.
TEST_F(RunFolder, ExportsAndRendersOfARunAreItsOwnFiles) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(out).exit_code, 0);
  auto r = run_cli("export " + shell_word(out) + " --format vtk --frames 0:1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("render " + shell_word(out) + " --size 16x12 --frames 0:1 --quiet --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "vtk" / "frames.pvd"));
  r = run(out, "--frames 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "vtk")) << "the scene exports nothing: the earlier export goes";
  EXPECT_FALSE(fs::exists(out / "render"));
}

TEST(RunFolderNames, OnlyTheNamesWispGivesInEachOfItsFoldersAreItsOwn) {
  EXPECT_TRUE(is_wisp_file_name("frames", "frame_00012.ply"));
  EXPECT_TRUE(is_wisp_file_name("frames", "frame_123456.ply.tmp-4242"));
  EXPECT_TRUE(is_wisp_file_name("checkpoints", "checkpoint_00006.wisp"));
  EXPECT_TRUE(is_wisp_file_name("vtk", "frames.pvd"));
  EXPECT_TRUE(is_wisp_file_name("render", "plume-under-a-plate.mp4"));
  EXPECT_TRUE(is_wisp_file_name("render", ".plume.gif.tmp-77"));
  EXPECT_TRUE(is_wisp_file_name("render", ".video-77"));
  EXPECT_FALSE(is_wisp_file_name("frames", "holiday.mp4"));
  EXPECT_FALSE(is_wisp_file_name("frames", "frames.pvd"));
  EXPECT_FALSE(is_wisp_file_name("frames", "frame_12.ply"));
  EXPECT_FALSE(is_wisp_file_name("frames", "notes.tmp-12"));
  EXPECT_FALSE(is_wisp_file_name("checkpoints", "frame_00006.ply"));
  EXPECT_FALSE(is_wisp_file_name("photos", "frame_00012.ply"));
}

// ---------------------------------------------------------------------------
// One writer at a time

TEST_F(RunFolder, ASecondWriterIsRefusedNamingTheProcessHoldingTheFolder) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(out, "--frames 2").exit_code, 0);
  auto held = FolderLock::take(out.string());
  ASSERT_TRUE(held) << held.error().text();
  const std::string pid = "PID " + std::to_string(::getpid());
  const auto before = read_text(out / "stats.jsonl");
  for (const std::string& args : {"run " + scene_ + " --out " + shell_word(out) + " --quiet",
                                  "run " + scene_ + " --resume " + shell_word(out) + " --quiet",
                                  "export " + shell_word(out) + " --format vtk",
                                  "render " + shell_word(out) + " --size 16x12 --quiet"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    expect_one_error_line(r, {out.string(), "another wisp (" + pid + ") is writing into this folder"});
  }
  EXPECT_EQ(read_text(out / "stats.jsonl"), before);
  EXPECT_FALSE(fs::exists(out / "vtk"));
  EXPECT_FALSE(fs::exists(out / "render"));
}

TEST_F(RunFolder, TwoRunsIntoOneFolderDoNotInterleave) {
  write_text(dir_ / "long.json", test::long_scene());
  const fs::path out = dir_ / "out";
  const pid_t first = test::start_cli("run " + shell_word(dir_ / "long.json") + " --out " + shell_word(out) +
                                          " --quiet --threads 1",
                                      dir_ / "err");
  ASSERT_TRUE(test::wait_for_frames(out, 2));
  const auto r = run_cli("run " + shell_word(dir_ / "long.json") + " --out " + shell_word(out) + " --quiet");
  ::kill(first, SIGTERM);
  EXPECT_EQ(test::wait_exit_code(first), 143);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {"another wisp (PID " + std::to_string(first) + ")"});
  // stats.jsonl is the first run's alone: frames 0, 1, 2, ... once each.
  const auto lines = lines_of(read_text(out / "stats.jsonl"));
  for (std::size_t k = 0; k < lines.size(); ++k) EXPECT_EQ(nlohmann::json::parse(lines[k])["frame"], k);
}

TEST_F(RunFolder, AKilledRunsLockIsNoObstacle) {
  write_text(dir_ / "long.json", test::long_scene());
  const fs::path out = dir_ / "out";
  const pid_t first = test::start_cli("run " + shell_word(dir_ / "long.json") + " --out " + shell_word(out) +
                                          " --quiet --threads 1 --checkpoint-every 1",
                                      dir_ / "err");
  ASSERT_TRUE(test::wait_for_frames(out, 2));
  ::kill(first, SIGKILL);
  test::wait_exit_code(first);
  ASSERT_TRUE(fs::exists(out / ".wisp-lock"));
  // The run may have got further than two frames before the kill landed: the
  // resume asks for one frame past the last it wrote.
  const int next = static_cast<int>(lines_of(read_text(out / "stats.jsonl")).size());
  const auto r = run_cli("run " + shell_word(dir_ / "long.json") + " --resume " + shell_word(out) +
                         " --quiet --frames " + std::to_string(next));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "frames" / frame_file_name(next)));
}

// ---------------------------------------------------------------------------
// Careless arguments and damaged runs

TEST_F(RunFolder, AnEmptyOutIsRefusedNotTakenAsTheDefault) {
  write_text(dir_ / "named.json", R"({"name": "empty out probe 16", "solver": {"particle_spacing": 0.05},
                                      "emitters": [{"rate": 100}], "output": {"frames": 1, "preview_every": 0}})");
  const fs::path fallback = fs::current_path() / "out" / "empty-out-probe-16";
  fs::remove_all(fallback);
  auto r = run_cli("run " + shell_word(dir_ / "named.json") + " --out '' --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {"--out: is empty"});
  EXPECT_FALSE(fs::exists(fallback));
  fs::remove_all(fallback);
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(out, "--frames 1").exit_code, 0);
  for (const char* sub : {"export", "render"}) {
    r = run_cli(std::string(sub) + " " + shell_word(out) + (sub[0] == 'e' ? " --format vtk" : "") + " --out ''");
    EXPECT_EQ(r.exit_code, 2) << sub << ": " << r.err;
    expect_one_error_line(r, {"--out: is empty"});
  }
  EXPECT_FALSE(fs::exists(out / "vtk"));
}

TEST_F(RunFolder, ResumingToFewerFramesThanCheckpointedIsRefusedAndChangesNothing) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(out).exit_code, 0);
  const std::string scene_before = read_text(out / "scene.resolved.json");
  const std::string stats_before = read_text(out / "stats.jsonl");
  auto r = resume(out, "--frames 3");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {out.string(), "checkpoint is of frame 6", "--frames 7"});
  for (int f = 0; f <= 6; ++f) EXPECT_TRUE(fs::exists(out / "frames" / frame_file_name(f))) << f;
  EXPECT_EQ(read_text(out / "scene.resolved.json"), scene_before);
  EXPECT_EQ(read_text(out / "stats.jsonl"), stats_before);
  // Resuming a run that is complete says so, and succeeds.
  r = resume(out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("is already complete"), std::string::npos) << r.out;
  EXPECT_EQ(read_text(out / "stats.jsonl"), stats_before);
}

TEST_F(RunFolder, AResumeWhoseStatsWereDeletedIsRefused) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(out, "--frames 4").exit_code, 0);
  fs::remove(out / "stats.jsonl");
  const auto r = resume(out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {"stats.jsonl: is missing", "checkpoint of frame 4", "--force"});
  EXPECT_FALSE(fs::exists(out / "frames" / frame_file_name(5)));
}

TEST_F(RunFolder, AResumeWhoseStatsAreCutShortIsRefusedOrWithForceCutBackToWholeLines) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(out, "--frames 4").exit_code, 0);
  const std::string stats = read_text(out / "stats.jsonl");
  const auto lines = lines_of(stats);
  ASSERT_EQ(lines.size(), 5u);
  // Two whole lines and half of the third.
  write_text(out / "stats.jsonl", lines[0] + "\n" + lines[1] + "\n" + lines[2].substr(0, 40));
  auto r = resume(out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {"stats.jsonl: holds whole records of frames 0 to 1 only", "line 3"});
  r = resume(out, "--force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("resuming without them (--force)"), std::string::npos) << r.err;
  const auto after = lines_of(read_text(out / "stats.jsonl"));
  ASSERT_EQ(after.size(), 4u) << "frames 0, 1, then 5 and 6 after the checkpoint";
  for (const auto& l : after) EXPECT_TRUE(nlohmann::json::accept(l)) << l;
  EXPECT_EQ(nlohmann::json::parse(after[2])["frame"], 5);
}

TEST_F(RunFolder, AResumeWhoseFramesWereDeletedOrDamagedIsRefusedUnlessForced) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(out, "--frames 4").exit_code, 0);
  const std::string frame2 = read_text(out / "frames" / frame_file_name(2));
  write_text(out / "frames" / frame_file_name(2), frame2.substr(0, frame2.size() - 7));
  auto r = resume(out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {"frame_00002.ply damaged"});
  fs::remove_all(out / "frames");
  r = resume(out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, {"frame_00000.ply, frame_00001.ply, frame_00002.ply, frame_00003.ply and 1 more missing"});
  r = resume(out, "--force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "frames" / frame_file_name(6)));
}

}  // namespace
}  // namespace wisp
