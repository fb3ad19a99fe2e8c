#pragma once
// Helpers shared by the tests: paths, running the wisp command, scenes.

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "wisp/particles.h"
#include "wisp/scene_load.h"

namespace wisp::test {

inline std::string source_path(const std::string& rel) { return std::string(WISP_SOURCE_DIR) + "/" + rel; }

// A fresh, empty folder under the system temp folder.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("wisp-test-" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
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

// Runs the wisp executable with `args` (shell words) and captures its output.
inline CliResult run_cli(const std::string& args) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const auto out = dir / ("wisp-cli-" + tag + ".out"), err = dir / ("wisp-cli-" + tag + ".err");
  const std::string cmd = std::string(WISP_CLI) + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// Loads a scene from text; the test fails (and returns a default scene) if it is invalid.
inline SceneDef scene_from(const std::string& json) {
  auto s = parse_scene(json);
  if (!s) {
    ADD_FAILURE() << "scene did not load: " << s.error().text();
    return SceneDef{};
  }
  return *s;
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
