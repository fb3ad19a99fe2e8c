#pragma once
// Playing back a finished run from its frame files: a loader thread reads
// the frame the timeline asks for (the latest request wins, so dragging the
// slider never queues up reads), poses the colliders at that frame's time
// and publishes it as a snapshot, as the live simulation does.

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "viewer/snapshot.h"
#include "wisp/frames.h"
#include "wisp/geometry.h"

namespace wisp::viewer {

class Playback {
 public:
  Playback(RunFolder run, SceneGeometry geometry, SnapshotChannel& out);
  ~Playback();
  Playback(const Playback&) = delete;
  Playback& operator=(const Playback&) = delete;

  const RunFolder& run() const { return run_; }
  std::size_t frame_count() const { return run_.frames.size(); }
  // Asks for the frame at `index` in run().frames.
  void request(std::size_t index);
  std::size_t requested() const;
  // The index of the frame last published; -1 before the first.
  long shown() const;
  // Why the last frame asked for could not be read; empty when it could.
  std::string error() const;

 private:
  void run_loader();

  const RunFolder run_;
  SceneGeometry geometry_;  // the loader thread's
  SnapshotChannel& out_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool quit_ = false;
  std::size_t requested_ = 0;
  long shown_ = -1;
  long loading_ = -1;
  std::string error_;

  std::thread thread_;  // last: it starts once everything above exists
};

}  // namespace wisp::viewer
