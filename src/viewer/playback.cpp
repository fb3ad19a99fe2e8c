#include "viewer/playback.h"

#include <utility>

namespace wisp::viewer {

Playback::Playback(RunFolder run, SceneGeometry geometry, SnapshotChannel& out)
    : run_(std::move(run)), geometry_(std::move(geometry)), out_(out), thread_([this] { run_loader(); }) {}

Playback::~Playback() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Playback::request(std::size_t index) {
  {
    std::lock_guard lock(mutex_);
    requested_ = run_.frames.empty() ? 0 : std::min(index, run_.frames.size() - 1);
  }
  wake_.notify_all();
}

std::size_t Playback::requested() const {
  std::lock_guard lock(mutex_);
  return requested_;
}

long Playback::shown() const {
  std::lock_guard lock(mutex_);
  return shown_;
}

std::string Playback::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void Playback::run_loader() {
  for (;;) {
    std::size_t index = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || static_cast<long>(requested_) != loading_; });
      if (quit_ || run_.frames.empty()) return;
      index = requested_;
      loading_ = static_cast<long>(index);
    }
    const int frame = run_.frames[index];
    auto particles = read_frame(run_.frame_path(frame));
    if (!particles) {
      std::lock_guard lock(mutex_);
      error_ = particles.error().text();
      continue;
    }
    std::shared_ptr<Snapshot> s = out_.acquire();
    fill_particles(*particles, run_.scene, *s);
    s->time = run_.frame_time(frame);
    s->frame = frame;
    s->steps = 0;
    s->last_dt = 0;
    s->profile = Profile{};
    s->steps_per_second = 0;
    geometry_.set_time(s->time);
    s->placements.resize(geometry_.size());
    for (std::size_t c = 0; c < geometry_.size(); ++c) s->placements[c] = geometry_.placement(c);
    out_.publish(std::move(s));
    std::lock_guard lock(mutex_);
    shown_ = static_cast<long>(index);
    error_.clear();
  }
}

}  // namespace wisp::viewer
