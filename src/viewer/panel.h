#pragma once
// The panel along the window's left edge: the controls, what the simulation
// is doing and how long each stage of its step takes, how the particles are
// drawn, files (screenshots, recordings, edited scenes), and every setting of
// the scene, editable while it runs (read-only when playing back a run).

#include <cstddef>
#include <optional>
#include <string>

#include "viewer/particle_colors.h"
#include "viewer/particle_renderer.h"
#include "viewer/sim_thread.h"
#include "viewer/snapshot.h"
#include "wisp/scene.h"

namespace wisp::viewer {

// How the particles are drawn: the viewer's own settings, not the scene's.
struct ViewSettings {
  ColorMode color = "composition";
  Blend blend = Blend::alpha;
  float size = 1.5f;      // sprite diameter, in particle spacings
  float opacity = 0.35f;  // multiplies each particle's own
  bool show_air = false;  // air mode: draw the air's particles too (coloured by speed they show the flow)
};

// What the panel shows this frame.
struct PanelInput {
  const Snapshot* snapshot = nullptr;  // null until the first is published
  const SimStatus* sim = nullptr;      // live simulation
  // Playback of a run: its frame numbers, which is on screen, whether playing.
  const std::vector<int>* frames = nullptr;
  std::size_t frame_index = 0;
  bool playing = false;
  std::string playback_error;
  double draw_fps = 0;
  Legend legend;
};

// What the user asked for this frame.
struct PanelActions {
  bool play_pause = false, step = false, reset = false, screenshot = false, frame_smoke = false;
  std::optional<std::size_t> seek;  // playback: show this frame index
};

class Panel {
 public:
  Panel(const SceneDef& scene, bool live);

  PanelActions draw(const PanelInput& in, ViewSettings& view);
  // The edited settings, validated, once after each edit is let go of.
  std::optional<SceneDef> take_settings();
  // A line under the file buttons: where a screenshot went, or why not.
  void tell(std::string message, bool error);

  bool recording() const { return recording_; }
  const std::string& recording_folder() const { return record_folder_; }
  void stop_recording(std::string why);

 private:
  void draw_controls(const PanelInput& in, PanelActions& act);
  void draw_statistics(const PanelInput& in) const;
  void draw_view(const PanelInput& in, ViewSettings& view, PanelActions& act) const;
  void draw_files(PanelActions& act);
  void draw_settings();
  void save_settings();

  SceneDef edited_;
  const bool live_;
  bool dirty_ = false;             // edited since the last validation
  std::string settings_error_;     // why the edited settings are refused
  std::optional<SceneDef> ready_;  // validated, not yet taken
  std::string save_path_;
  std::string record_folder_ = "wisp_recording";
  bool recording_ = false;
  std::string message_;
  bool message_is_error_ = false;
};

}  // namespace wisp::viewer
