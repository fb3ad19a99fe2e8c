// What a run does when the world around its process fails: a reader of its
// stderr that went away, a terminal hang-up, threads the system will not give.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_process.h"
#include "support.h"
#include "wisp/run.h"

namespace wisp {
namespace {

namespace fs = std::filesystem;
using test::lines_of;
using test::read_text;
using test::run_cli;
using test::shell_word;
using test::write_text;

class RunSignals : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("run-signals-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    write_text(dir_ / "long.json", test::long_scene());
    write_text(dir_ / "short.json", test::short_scene());
  }
  fs::path dir_;
};

// stderr is a pipe whose reader is gone before wisp starts (as after
// `wisp run ... 2>&1 | head -1` once head has its line): every progress line
// fails to be written, and the run must go on to its end regardless.
TEST_F(RunSignals, AClosedStderrDoesNotEndTheRun) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);  // no reader, ever
  const fs::path out = dir_ / "out";
  const std::string cmd = "exec " + std::string(wisp::test::cli_path()) + " run " + shell_word(dir_ / "short.json") + " --out " +
                          shell_word(out) + " --frames 6 --threads 2 >/dev/null";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], STDERR_FILENO);
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(lines_of(read_text(out / "stats.jsonl")).size(), 7u);
  EXPECT_TRUE(fs::exists(out / "frames" / frame_file_name(6)));
}

TEST_F(RunSignals, AHangUpStopsWithACheckpointAndTheResumeCommandAndExit129) {
  const fs::path out = dir_ / "out";
  const std::string scene = shell_word(dir_ / "long.json");
  const pid_t pid = test::start_cli("run " + scene + " --out " + shell_word(out) + " --quiet --threads 2", dir_ / "err");
  ASSERT_TRUE(test::wait_for_frames(out, 3));
  ::kill(pid, SIGHUP);
  EXPECT_EQ(test::wait_exit_code(pid), 129);
  const std::string err = read_text(dir_ / "err");
  EXPECT_NE(err.find("wisp: stopped by SIGHUP at t = "), std::string::npos) << err;
  EXPECT_NE(err.find("--resume " + out.string()), std::string::npos) << err;
  bool checkpoint = false;
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) checkpoint |= e.path().extension() == ".wisp";
  EXPECT_TRUE(checkpoint);
  const auto r = run_cli("run " + scene + " --resume " + shell_word(out) + " --frames 4 --quiet --threads 2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "frames" / frame_file_name(4)));
}

// A stack no system can give (200 TB) makes every thread creation fail, as a
// limit on processes or memory would: the OpenMP runtime's own failure would
// print its message and exit 1.
TEST_F(RunSignals, ThreadsThatCannotBeCreatedAreAOneLineErrorWithExit2) {
  ::setenv("OMP_STACKSIZE", "200000G", 1);
  const auto r = run_cli("run " + shell_word(dir_ / "short.json") + " --out " + shell_word(dir_ / "out") +
                         " --quiet --threads 2");
  ::unsetenv("OMP_STACKSIZE");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("wisp: error: cannot start 2 threads (", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("--threads"), std::string::npos) << lines[0];
  EXPECT_EQ(r.err.find("libgomp"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "frames")) << "refused before anything is written";
}

}  // namespace
}  // namespace wisp
