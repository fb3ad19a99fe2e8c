#pragma once
// wisp view: a window onto a scene as it simulates, or onto a finished run
// played back from its frame files. The command line builds ViewOptions and
// reports what comes back; nothing here prints or exits.

#include <cstdint>
#include <optional>
#include <string>

#include "viewer/particle_colors.h"
#include "viewer/particle_renderer.h"
#include "wisp/error.h"
#include "wisp/vec3.h"

namespace wisp::viewer {

struct FixedCamera {
  Vec3 eye, target;  // m
};

struct ViewOptions {
  std::string input;                 // a scene file (.json) or a run's output folder
  int width = 1280, height = 800;    // window, px
  std::optional<ColorMode> color;    // unset: the scene's output.preview_color
  Blend blend = Blend::alpha;
  int threads = 0;                   // simulation threads, 0 = every core but one (it draws)
  std::optional<FixedCamera> camera; // unset: framed on the domain
  bool paused = false;               // start with the simulation (or playback) paused
  // Headless: advance this many frames (simulated, or of the playback), save
  // a picture of the window to `screenshot` and return.
  std::string screenshot;
  int frames = 0;
  // Benchmark: draw continuously for this long (s), the camera turning, and
  // return the measured rate.
  double benchmark_seconds = 0;
};

struct ViewReport {
  std::size_t particles = 0;   // in the last drawn snapshot
  uint64_t frames_drawn = 0;
  double seconds = 0;          // wall clock the count covers
  double fps = 0;              // frames_drawn / seconds
  int shown_frame = 0;         // the output frame on screen at the end
  int width = 0, height = 0;   // framebuffer, px
  bool simulating = false;     // the simulation was running while drawing
};

Expected<ViewReport> run_viewer(const ViewOptions& options);

}  // namespace wisp::viewer
