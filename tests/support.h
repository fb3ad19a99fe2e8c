#pragma once
// Helpers shared by the tests: paths, running the wisp command, scenes.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "paths.h"
#include "wisp/particles.h"
#include "wisp/scene_load.h"

namespace wisp::test {

inline std::string source_path(const std::string& rel) { return std::string(wisp::source_dir()) + "/" + rel; }

// A fresh, empty folder under the system temp folder, named by the test's
// process so that tests running side by side (ctest -j) never share one. The
// folders a process made are removed when it exits, unless WISP_KEEP_TEST_DIRS
// is set (to look at what a failing test wrote).
inline std::filesystem::path temp_dir(const std::string& name) {
  static struct Cleanup {
    std::vector<std::filesystem::path> made;
    ~Cleanup() {
      if (std::getenv("WISP_KEEP_TEST_DIRS")) return;
      std::error_code ec;
      for (const auto& p : made) std::filesystem::remove_all(p, ec);
    }
  } cleanup_at_exit;
  const auto p = std::filesystem::temp_directory_path() / ("wisp-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  cleanup_at_exit.made.push_back(p);
  return p;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// p quoted for the shell. Appended piece by piece: "'" + std::string draws a
// spurious -Wrestrict warning.
inline std::string shell_word(const std::filesystem::path& p) {
  std::string s(1, '\'');
  s += p.string();
  s += '\'';
  return s;
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs a shell command line and captures its output; `{wisp}` in it stands
// for the wisp executable. Standard input is /dev/null.
inline CliResult run_shell(const std::string& line) {
  static int counter = 0;
  std::string cmd = line;
  const std::string wisp = cli_path();
  for (std::size_t at = 0; (at = cmd.find("{wisp}", at)) != std::string::npos; at += wisp.size()) {
    cmd.replace(at, 6, wisp);
  }
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const auto out = dir / ("wisp-sh-" + tag + ".out"), err = dir / ("wisp-sh-" + tag + ".err");
  const int status = std::system(("{ " + cmd + " ; } >" + out.string() + " 2>" + err.string() + " </dev/null").c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// Runs the wisp executable with `args` (shell words) and captures its output.
inline CliResult run_cli(const std::string& args) { return run_shell("{wisp} " + args); }

// Loads a scene from text; the test fails (and returns a default scene) if it is invalid.
inline SceneDef scene_from(const std::string& json) {
  auto s = parse_scene(json);
  if (!s) {
    ADD_FAILURE() << "scene did not load: " << s.error().text();
    return SceneDef{};
  }
  return *s;
}

// The error a scene's text is refused with; the test fails if it loads.
inline Error rejection_of(const std::string& json) {
  auto s = parse_scene(json);
  if (s) {
    ADD_FAILURE() << "expected the scene to be rejected:\n" << json;
    return Error{};
  }
  return s.error();
}

// The pointer an error names (its `where` is "<string>: /pointer" for scene text).
inline std::string pointer_of(const Error& e) {
  const auto at = e.where.find(": ");
  return at == std::string::npos ? e.where : e.where.substr(at + 2);
}

// The scene with its colliders built, for a World or pictures; the test fails
// (and gets a scene without colliders) if they cannot be.
inline std::shared_ptr<const CompiledScene> compiled(SceneDef scene) {
  auto c = compile_scene(std::move(scene));
  if (!c) {
    ADD_FAILURE() << "scene did not compile: " << c.error().text();
    return *compile_scene(SceneDef{});
  }
  return *c;
}

// |sum of m v| over the particles (kg m/s), with each particle's mass, and
// in abs_sum the sum of |m v|, the scale a momentum error is measured against.
inline double total_momentum(const Particles& P, double& abs_sum) {
  const auto& c = P.core();
  const auto mass = P.f32(P.find("mass"));
  double px = 0, py = 0, pz = 0;
  abs_sum = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double m = mass[i];
    const double vx = P.f32(c.vx)[i], vy = P.f32(c.vy)[i], vz = P.f32(c.vz)[i];
    px += m * vx; py += m * vy; pz += m * vz;
    abs_sum += m * std::sqrt(vx * vx + vy * vy + vz * vz);
  }
  return std::sqrt(px * px + py * py + pz * pz);
}

// sum of m X over the particles for the f32 attribute `name` (kg of a species or aerosol).
inline double total_of(const Particles& P, const std::string& name) {
  const auto mass = P.f32(P.find("mass"));
  const auto x = P.f32(P.find(name));
  double s = 0;
  for (std::size_t i = 0; i < P.size(); ++i) s += double(mass[i]) * x[i];
  return s;
}

}  // namespace wisp::test
