#pragma once
// The viewer's main loop: take the newest snapshot, handle the mouse, the
// keys and the panel, draw, and in headless runs save the picture or the
// measured frame rate once there is something to show.

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "viewer/box_renderer.h"
#include "viewer/camera.h"
#include "viewer/controls.h"
#include "viewer/depth_sort.h"
#include "viewer/gui.h"
#include "viewer/panel.h"
#include "viewer/particle_renderer.h"
#include "viewer/playback.h"
#include "viewer/sim_thread.h"
#include "viewer/snapshot.h"
#include "viewer/surface_renderer.h"
#include "viewer/viewer.h"
#include "viewer/window.h"
#include "wisp/frames.h"
#include "wisp/geometry.h"
#include "wisp/scene.h"

namespace wisp::viewer {

// The window and what draws into it, made before the loop starts.
struct Graphics {
  std::unique_ptr<Window> window;
  std::unique_ptr<Gui> gui;
  std::unique_ptr<ParticleRenderer> particles;
  std::unique_ptr<SurfaceRenderer> surfaces;
  std::unique_ptr<BoxRenderer> box;
};

class App {
 public:
  // A live simulation of `scene`.
  App(const ViewOptions& options, std::shared_ptr<const CompiledScene> scene, SceneGeometry geometry,
      Graphics graphics);
  // A finished run played back.
  App(const ViewOptions& options, RunFolder run, SceneGeometry geometry, Graphics graphics);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  Expected<ViewReport> run();

 private:
  using Clock = std::chrono::steady_clock;

  void init_view();
  bool take_snapshot();
  void advance_playback(double dt);
  void act(const PanelActions& a);
  void apply_edits();
  void draw_scene(const Viewport& vp, int fb_width, int fb_height);
  void save_numbered_screenshot(int fb_width, int fb_height);
  void record_frame(int fb_width, int fb_height);
  // Headless: whether the frame asked for is on screen; an error when it never will be.
  Expected<bool> target_shown() const;
  ViewReport report() const;

  const ViewOptions options_;
  SceneDef base_;         // what the running world was built from (the run's scene in playback)
  SceneDef latest_sent_;  // the last settings handed to the simulation: the next reset's
  Graphics gfx_;          // before the threads: they outlive none of it
  SnapshotChannel channel_;
  std::unique_ptr<SimThread> sim_;
  std::unique_ptr<Playback> playback_;
  std::unique_ptr<Panel> panel_;

  ViewSettings view_;
  OrbitCamera camera_;
  std::shared_ptr<const Snapshot> shown_;
  std::vector<uint32_t> rgba_;
  Legend legend_;
  std::optional<ColorMode> colored_as_;
  bool colored_air_ = false;  // the show_air the colours were made for
  DepthSorter sorter_;
  bool order_stale_ = true;
  Vec3 sorted_eye_, sorted_forward_;
  SimStatus sim_status_;

  bool playing_ = true;         // playback
  double playback_clock_ = 0;   // s since the frame on screen was asked for
  std::size_t target_index_ = 0;

  bool was_recording_ = false;
  int recorded_ = 0;
  uint64_t recorded_serial_ = 0;
  bool gl_error_told_ = false;

  uint64_t frames_drawn_ = 0;
  double draw_fps_ = 0;
  Clock::time_point fps_start_;
  uint64_t fps_frames_ = 0;
  std::optional<Clock::time_point> bench_start_;
  uint64_t bench_frames_ = 0;
  double bench_seconds_ = 0;
  int fb_width_ = 0, fb_height_ = 0;
};

}  // namespace wisp::viewer
