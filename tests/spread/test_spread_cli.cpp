// `mpirun -np N wisp run`: a run spread over processes writes what one
// process writes, byte for byte, resumes onto another process count, and
// stops whole when a process dies (include/wisp/spread.h, src/mpi/).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

#include "cli_process.h"
#include "support.h"

namespace fs = std::filesystem;
using namespace wisp::test;

namespace {

// mpirun with n processes of one thread each; as root it must be told that
// root may run it, and on two cores that three processes may share them.
std::string mpirun(int n) {
  std::string s = "mpirun --oversubscribe -np " + std::to_string(n);
  if (::geteuid() == 0) s += " --allow-run-as-root";
  return s + " {wisp}";
}

std::string scene() { return shell_word(source_path("tests/scenes/spread_mixed.json")); }

// stats.jsonl less each line's wall time, the one field that is the machine's.
std::string stats_without_wall_time(const fs::path& dir) {
  std::string out;
  for (std::string line : lines_of(read_text(dir / "stats.jsonl"))) {
    const auto at = line.find("\"wall_seconds\":");
    if (at != std::string::npos) line.erase(at, line.find_first_of(",}", at) - at);
    out += line + "\n";
  }
  return out;
}

// Every frame file of a and b, compared byte for byte.
void expect_same_frames(const fs::path& a, const fs::path& b, int frames) {
  for (int f = 0; f <= frames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frames/frame_%05d.ply", f);
    const std::string fa = read_text(a / name), fb = read_text(b / name);
    ASSERT_FALSE(fa.empty()) << a / name;
    EXPECT_TRUE(fa == fb) << name << " differs between " << a << " and " << b;
  }
  // The pictures, which every process draws its own particles into, and
  // the VTK exports, which each writes its own rows of; a VDB file carries a
  // random id of its own, so only its size can be compared.
  for (const char* folder : {"previews", "render", "vdb", "vtk"}) {
    if (!fs::is_directory(a / folder)) continue;
    for (const auto& entry : fs::directory_iterator(a / folder)) {
      const fs::path name = fs::path(folder) / entry.path().filename();
      ASSERT_TRUE(fs::exists(b / name)) << b / name;
      if (std::string(folder) == "vdb") {
        EXPECT_EQ(fs::file_size(a / name), fs::file_size(b / name)) << name;
      } else {
        EXPECT_TRUE(read_text(a / name) == read_text(b / name)) << name << " differs between " << a << " and " << b;
      }
    }
  }
}

// Whether a binary PLY holds as many bytes as its header says.
bool whole_ply(const std::string& bytes) {
  const auto end = bytes.find("end_header\n");
  if (end == std::string::npos) return false;
  std::istringstream header(bytes.substr(0, end));
  std::string word;
  std::size_t count = 0, row = 0;
  while (header >> word) {
    if (word == "vertex") header >> count;
    if (word != "property") continue;
    header >> word;
    row += word == "uchar" ? 1 : 4;
  }
  return bytes.size() == end + 11 + count * row;
}

}  // namespace

// `wisp run` of a scene in one process of two threads, then over 2 and 3
// processes of one: the same frame files and stats.
static void expect_same_run_over_processes(const std::string& name, const std::string& scene_file, int frames) {
  const fs::path dir = temp_dir(name);
  const auto one = run_cli("run " + scene_file + " --out " + shell_word(dir / "one") + " --quiet --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  for (int n : {2, 3}) {
    const fs::path out = dir / (n == 2 ? "two" : "three");
    const auto r = run_shell(mpirun(n) + " run " + scene_file + " --out " + shell_word(out) + " --threads 1");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The first process alone speaks: one summary.
    EXPECT_EQ(r.out.find("frames,"), r.out.rfind("frames,")) << r.out;
    expect_same_frames(dir / "one", out, frames);
    EXPECT_EQ(stats_without_wall_time(dir / "one"), stats_without_wall_time(out)) << n << " processes";
  }
}

TEST(Spread, OneTwoAndThreeProcessesWriteTheSameFramesAndStats) {
  expect_same_run_over_processes("spread-same", scene(), 15);
}

// A closed box of air, solved with dfsph.
TEST(Spread, AirModeInAClosedBoxWritesTheSameFramesOverTwoAndThreeProcesses) {
  expect_same_run_over_processes("spread-air", shell_word(source_path("tests/scenes/spread_air.json")), 12);
}

// Wind through open faces of a box of air, round an obstacle: inflow,
// outflow and the refilled buffers; a preview, a render, a VDB grid and a
// VTK file every sixth frame, of every process's particles.
TEST(Spread, AirThroughOpenFacesWritesTheSameFramesOverTwoAndThreeProcesses) {
  expect_same_run_over_processes("spread-air-open", shell_word(source_path("tests/scenes/spread_air_open.json")), 12);
}

TEST(Spread, ARunOfTwoProcessesResumesOnThreeAsItWouldHaveGoneOn) {
  const fs::path dir = temp_dir("spread-resume");
  const auto straight = run_cli("run " + scene() + " --out " + shell_word(dir / "straight") + " --quiet --threads 2");
  ASSERT_EQ(straight.exit_code, 0) << straight.err;
  const fs::path out = dir / "spread";
  const auto first = run_shell(mpirun(2) + " run " + scene() + " --out " + shell_word(out) +
                               " --frames 8 --checkpoint-every 4 --quiet --threads 1");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto rest = run_shell(mpirun(3) + " run " + scene() + " --resume " + shell_word(out) + " --frames 15 --quiet --threads 1");
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  EXPECT_NE(rest.out.find("resumed from the checkpoint of frame 8"), std::string::npos) << rest.out;
  expect_same_frames(dir / "straight", out, 15);
}

TEST(Spread, AProcessKilledMidRunEndsEveryProcessAndLeavesWholeFrames) {
  const fs::path dir = temp_dir("spread-killed"), out = dir / "run";
  write_text(dir / "long.json", long_scene());
  const pid_t pid = start_shell(mpirun(2) + " run " + shell_word(dir / "long.json") + " --out " + shell_word(out) +
                                    " --quiet --threads 1",
                                dir / "err");
  ASSERT_TRUE(wait_for_frames(out, 3));
  // One of the processes (the newest wisp started; mpirun's and the shell's
  // own command lines do not begin with the program).
  const std::string mine = "^" + std::string(cli_path()) + " run " + (dir / "long.json").string();
  const auto who = run_shell("pgrep -n -f " + shell_word(mine));
  ASSERT_FALSE(who.out.empty());
  ASSERT_EQ(::kill(std::stoi(who.out), SIGKILL), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const int code = wait_exit_code(pid);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(code, 0);
  EXPECT_LT(waited, 30.0) << "a process left waiting for the killed one";
  const auto left = run_shell("pgrep -f " + shell_word(mine));
  EXPECT_TRUE(left.out.empty()) << "still running: " << left.out;
  // Every frame file there is whole. The frame being written when the
  // process died, which every process writes its part of, may be left under
  // its temporary name, never under the frame's.
  int frames = 0, unfinished = 0;
  for (const auto& e : fs::directory_iterator(out / "frames")) {
    const std::string name = e.path().filename().string();
    if (name.find(".ply.tmp-") != std::string::npos) {
      ++unfinished;
      continue;
    }
    EXPECT_EQ(e.path().extension(), ".ply") << e.path();
    EXPECT_TRUE(whole_ply(read_text(e.path()))) << e.path();
    ++frames;
  }
  EXPECT_GE(frames, 3);
  EXPECT_LE(unfinished, 1);
  // The next run in the folder removes it before it writes.
  const auto again = run_shell(mpirun(2) + " run " + shell_word(dir / "long.json") + " --out " + shell_word(out) +
                               " --frames 1 --quiet --threads 1");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  for (const auto& e : fs::directory_iterator(out / "frames")) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path() << " left behind";
  }
}

// A frame file that cannot be put in place (a folder stands at its name)
// stops every process with the output error's exit code, said once, and
// leaves the frames before it whole and no temporary file.
TEST(Spread, AFrameThatCannotBeWrittenStopsEveryProcessWithExitCodeFour) {
  const fs::path dir = temp_dir("spread-unwritable"), out = dir / "run";
  write_text(dir / "long.json", long_scene());
  const pid_t pid = start_shell(mpirun(2) + " run " + shell_word(dir / "long.json") + " --out " + shell_word(out) +
                                    " --quiet --threads 1",
                                dir / "err");
  ASSERT_TRUE(wait_for_frames(out, 2));
  fs::create_directories(out / "frames" / "frame_00080.ply");
  write_text(out / "frames" / "frame_00080.ply" / "keep", "");
  EXPECT_EQ(wait_exit_code(pid), 4);
  const std::string err = read_text(dir / "err");
  EXPECT_NE(err.find("frame_00080.ply: cannot rename into place"), std::string::npos) << err;
  EXPECT_EQ(err.find("wisp: error:"), err.rfind("wisp: error:")) << "said once: " << err;
  const std::string mine = "^" + std::string(cli_path()) + " run " + (dir / "long.json").string();
  EXPECT_TRUE(run_shell("pgrep -f " + shell_word(mine)).out.empty()) << "a process is still running";
  int frames = 0;
  for (const auto& e : fs::directory_iterator(out / "frames")) {
    if (e.path().filename() == "frame_00080.ply") continue;
    EXPECT_EQ(e.path().extension(), ".ply") << e.path() << " left behind";
    EXPECT_TRUE(whole_ply(read_text(e.path()))) << e.path();
    ++frames;
  }
  EXPECT_EQ(frames, 80);  // 0 to 79
  EXPECT_EQ(lines_of(read_text(out / "stats.jsonl")).size(), 80u);
}

// A band of air round the smoke is found by one process alone: spread over
// processes it is refused before anything is written, with the input error's
// exit code, said once.
TEST(Spread, ABandOfAirIsRefusedOverProcessesWithExitCodeTwo) {
  const fs::path dir = temp_dir("spread-band"), out = dir / "run";
  write_text(dir / "band.json", R"({
    "domain": {"min": [0, 0, 0], "max": [0.3, 0.3, 0.3], "boundary": "closed"},
    "ambient": {"air": true, "air_band": 0.1},
    "solver": {"particle_spacing": 0.02},
    "compositions": {"smoke": {}},
    "emitters": [{"composition": "smoke", "mode": "burst", "temperature": 350,
                  "shape": {"type": "sphere", "center": [0.15, 0.1, 0.15], "radius": 0.04}}],
    "output": {"frames": 2}
  })");
  const CliResult r = run_shell(mpirun(2) + " run " + shell_word(dir / "band.json") + " --out " + shell_word(out) +
                                " --quiet --threads 1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("band.json: /ambient/air_band: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("one process"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("wisp: error:"), r.err.rfind("wisp: error:")) << "said once: " << r.err;
  EXPECT_FALSE(fs::exists(out / "frames")) << "nothing written";
}

// SIGTERM to mpirun reaches every process: they stop after the same step,
// the first writes a checkpoint, and the run resumes to what it would have
// been.
TEST(Spread, SigtermToMpirunStopsEveryProcessWithACheckpointThatResumes) {
  const fs::path dir = temp_dir("spread-sigterm"), out = dir / "run";
  write_text(dir / "scene.json", long_scene());
  const pid_t pid = start_shell(mpirun(2) + " run " + shell_word(dir / "scene.json") + " --out " + shell_word(out) +
                                    " --quiet --threads 1 --checkpoint-every 5",
                                dir / "err");
  ASSERT_TRUE(wait_for_frames(out, 4));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  const int code = wait_exit_code(pid);
  EXPECT_NE(code, 0);
  const std::string err = read_text(dir / "err");
  EXPECT_NE(err.find("stopped by SIGTERM"), std::string::npos) << err;
  EXPECT_EQ(err.find("stopped by SIGTERM"), err.rfind("stopped by SIGTERM")) << "said once: " << err;
  const auto lines = static_cast<int>(lines_of(read_text(out / "stats.jsonl")).size());
  ASSERT_LT(lines, 121) << "it did not stop";
  // Resumed on 3 processes a few frames on, it ends as a straight run of one does.
  const int frames = lines + 2;
  const auto rest = run_shell(mpirun(3) + " run " + shell_word(dir / "scene.json") + " --resume " + shell_word(out) +
                              " --frames " + std::to_string(frames) + " --quiet --threads 1");
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  const auto straight = run_cli("run " + shell_word(dir / "scene.json") + " --out " + shell_word(dir / "straight") +
                                " --frames " + std::to_string(frames) + " --quiet --threads 2");
  ASSERT_EQ(straight.exit_code, 0) << straight.err;
  expect_same_frames(dir / "straight", out, frames);
}

// wisp bench --suite mpi starts mpirun itself and times the block both ways.
TEST(Spread, TheMpiBenchmarkTimesTwoProcessesBesideTwoThreads) {
  const fs::path dir = temp_dir("spread-bench");
  const auto r = run_cli("bench --suite mpi --particles 20000 --steps 2 --repeats 1 --markdown " +
                         shell_word(dir / "mpi.md"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("1 process x 2 threads"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 processes x 1 thread"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("throughput of 2 processes x 1 thread over 1 process x 2 threads: "), std::string::npos);
  const std::string md = read_text(dir / "mpi.md");
  EXPECT_NE(md.find("#### Spread over processes"), std::string::npos) << md;
  // The spread row says what each process sent the other a step: some kB in
  // three messages (the exchange of particles, the ghost cells' places for
  // the refreshes, the density pass's values for the ghosts).
  const auto row = md.find("| 2 x 1 |");
  ASSERT_NE(row, std::string::npos) << md;
  EXPECT_NE(md.find("/ 3.0 |", row), std::string::npos) << md.substr(row, 200);
}

// With dfsph, the box of air at rest: each correction of the solves sends
// the ghosts' new values, so each process sends many messages a step.
TEST(Spread, TheMpiBenchmarkWithDfsphTimesTheBoxOfAir) {
  const fs::path dir = temp_dir("spread-bench-dfsph");
  const auto r = run_cli("bench --suite mpi --solver dfsph --particles 20000 --steps 2 --repeats 1 --markdown " +
                         shell_word(dir / "mpi.md"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("(air), 2 processes x 1 thread"), std::string::npos) << r.out;
  const std::string md = read_text(dir / "mpi.md");
  const auto row = md.find("| 2 x 1 |");
  ASSERT_NE(row, std::string::npos) << md;
  // "kB / messages |": the messages a step, past the exchange's one and the plan's one.
  const std::string line = md.substr(row, md.find('\n', row) - row);
  const auto slash = line.rfind(" / ");
  ASSERT_NE(slash, std::string::npos) << line;
  EXPECT_GT(std::stod(line.substr(slash + 3)), 4.0) << line;
}
