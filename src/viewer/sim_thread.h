#pragma once
// The live simulation on a thread of its own. The render thread talks to it
// only through messages (play, pause, step, reset, new settings) and reads
// only the snapshots it publishes, so a slow step never stalls drawing.
//
// New settings take effect between two steps without reaching into the
// engine: a fresh World is built from them and given the running world's
// saved state; if it accepts the state, it replaces the running world (the
// particles, the time and the emitters' streams carry over) and the new
// parameters apply from the next step. Settings it refuses wait for a reset.

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "viewer/snapshot.h"
#include "wisp/error.h"
#include "wisp/geometry.h"
#include "wisp/scene.h"
#include "wisp/world.h"

namespace wisp::viewer {

struct SimOptions {
  int threads = 0;          // for the step's parallel loops; 0 = every core
  bool playing = true;
  int stop_at_frame = -1;   // pause on reaching this output frame; < 0 = never
};

// What the panel shows of the simulation thread.
struct SimStatus {
  bool playing = false;
  bool building = true;     // a world is being built (at the start, on reset)
  bool applying = false;    // new settings are being tried
  bool reset_pending = false;  // some edited settings apply only on reset
  std::optional<Error> error;  // the last step failed (diverged); paused until reset
  std::string notice;       // what became of the latest edit
  std::vector<std::string> warnings;  // the world's latest warnings, oldest first
};

class SimThread {
 public:
  SimThread(std::shared_ptr<const CompiledScene> scene, SceneGeometry geometry, SnapshotChannel& out,
            SimOptions options);
  ~SimThread();
  SimThread(const SimThread&) = delete;
  SimThread& operator=(const SimThread&) = delete;

  void set_playing(bool on);
  void step_once();  // one time step, then paused
  void reset();      // a new world from the latest settings, at t = 0
  // Validated settings (parse_scene of them succeeded). `structural` ones
  // (spacing, domain, ...) are kept for the next reset without trying them.
  void apply(SceneDef settings, bool structural);
  SimStatus status() const;

 private:
  void run();
  void build();
  void advance();
  void try_apply(SceneDef settings);
  void publish(bool force);
  // Whether the loop has a message to handle before the next step.
  bool interrupted();

  SnapshotChannel& out_;
  const int threads_;
  const int stop_at_frame_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  // Guarded by mutex_: the messages and the status.
  bool quit_ = false, playing_ = false, step_requested_ = false, reset_requested_ = false;
  std::optional<SceneDef> pending_;  // settings to try before the next step
  SceneDef reset_scene_;             // what the next reset builds
  SimStatus status_;

  // The thread's own. Edited settings are compiled here, off the drawing
  // thread (a mesh's field comes from solid.cpp's cache when its file and
  // options are unchanged); null until the next build compiles scene_.
  SceneDef scene_;
  std::shared_ptr<const CompiledScene> compiled_;
  SceneGeometry geometry_;
  std::unique_ptr<World> world_;
  int frame_ = 0;
  bool single_step_ = false;
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_publish_{}, last_mark_{};
  double busy_seconds_ = 0;          // stepping, in the current profile window
  Profile shown_profile_;            // the last complete window's
  double shown_steps_per_second_ = 0;

  std::thread thread_;  // last: it starts once everything above exists
};

}  // namespace wisp::viewer
