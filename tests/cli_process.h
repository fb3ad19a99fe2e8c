#pragma once
// Helpers for tests that start the wisp command in the background, signal it
// or hold what it needs, and wait for it.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "support.h"

namespace wisp::test {

// Starts a shell command line (`{wisp}` in it stands for the wisp program)
// with stdout to /dev/null and stderr to err_file; returns its pid.
inline pid_t start_shell(std::string line, const std::filesystem::path& err_file) {
  const std::string wisp = cli_path();
  for (std::size_t at = 0; (at = line.find("{wisp}", at)) != std::string::npos; at += wisp.size()) {
    line.replace(at, 6, wisp);
  }
  const std::string cmd = "exec " + line + " >/dev/null 2>" + shell_word(err_file);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Starts `wisp ARGS` in the background, as start_shell.
inline pid_t start_cli(const std::string& args, const std::filesystem::path& err_file) {
  return start_shell("{wisp} " + args, err_file);
}

// The exit code of a child, or -1 when a signal ended it.
inline int wait_exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Waits until the run in `out` has written at least `frames` stats lines
// (gives up after 60 s, failing the test, so that a broken run cannot hang it).
inline bool wait_for_frames(const std::filesystem::path& out, std::size_t frames) {
  for (int k = 0; k < 3000; ++k) {
    if (lines_of(read_text(out / "stats.jsonl")).size() >= frames) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// A scene that runs for a while (minutes) at 2 threads: for signals and locks.
inline const char* long_scene() {
  return R"({
      "solver": {"particle_spacing": 0.02},
      "compositions": {"smoke": {"aerosol": {"loading": 0.005}}},
      "emitters": [{"rate": 3000, "velocity": [0, 0.5, 0], "temperature": 600, "lifetime": 6,
                    "shape": {"type": "disc", "center": [0, 0.05, 0], "radius": 0.1}}],
      "output": {"fps": 30, "frames": 120, "preview_every": 0}
    })";
}

// A scene of a few frames that runs in about a second, with checkpoints.
inline const char* short_scene() {
  return R"({
    "solver": {"particle_spacing": 0.05},
    "compositions": {"smoke": {"aerosol": {"loading": 0.005}}},
    "emitters": [{"rate": 300, "shape": {"type": "disc", "center": [0, 0.1, 0], "radius": 0.1}, "temperature": 500}],
    "output": {"fps": 30, "frames": 6, "preview_every": 0, "checkpoint_every": 2}
  })";
}

}  // namespace wisp::test
