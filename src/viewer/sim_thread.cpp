#include "viewer/sim_thread.h"

#include <fmt/format.h>

#include <exception>
#include <utility>

#include "wisp/run.h"
#include "wisp/scene_load.h"

namespace wisp::viewer {
namespace {

// A published snapshot at most this often while stepping: tiny scenes step
// thousands of times a second, and a copy per step would only be thrown away.
constexpr double kPublishInterval = 1.0 / 120.0;  // s
// Timings and steps/s are averaged over windows of this much stepping.
constexpr double kProfileWindow = 1.0;  // s
constexpr std::size_t kWarningsKept = 5;

}  // namespace

SimThread::SimThread(std::shared_ptr<const CompiledScene> scene, SceneGeometry geometry, SnapshotChannel& out,
                     SimOptions options)
    : out_(out),
      threads_(options.threads),
      stop_at_frame_(options.stop_at_frame),
      playing_(options.playing && options.stop_at_frame != 0),
      reset_scene_(scene->def()),
      scene_(scene->def()),
      compiled_(std::move(scene)),
      geometry_(std::move(geometry)),
      thread_([this] { run(); }) {}

SimThread::~SimThread() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void SimThread::set_playing(bool on) {
  {
    std::lock_guard lock(mutex_);
    playing_ = on && !status_.error;
  }
  wake_.notify_all();
}

void SimThread::step_once() {
  {
    std::lock_guard lock(mutex_);
    if (status_.error) return;
    playing_ = false;
    step_requested_ = true;
  }
  wake_.notify_all();
}

void SimThread::reset() {
  {
    std::lock_guard lock(mutex_);
    reset_requested_ = true;
  }
  wake_.notify_all();
}

void SimThread::apply(SceneDef settings, bool structural) {
  {
    std::lock_guard lock(mutex_);
    reset_scene_ = settings;
    if (structural) {
      status_.reset_pending = true;
      status_.notice = "the edited spacing, smoothing ratio or domain applies on reset (R)";
      pending_.reset();
    } else {
      pending_ = std::move(settings);
    }
  }
  wake_.notify_all();
}

SimStatus SimThread::status() const {
  std::lock_guard lock(mutex_);
  SimStatus s = status_;
  s.playing = playing_;
  return s;
}

bool SimThread::interrupted() {
  std::lock_guard lock(mutex_);
  return quit_ || reset_requested_ || pending_.has_value() || !playing_ || single_step_;
}

void SimThread::run() {
  // OpenMP's thread count belongs to the thread that sets it: this one runs the steps.
  set_threads(threads_);
  build();
  for (;;) {
    std::optional<SceneDef> settings;
    bool reset = false, go = false;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] {
        return quit_ || reset_requested_ || pending_.has_value() || step_requested_ ||
               (playing_ && world_ != nullptr);
      });
      if (quit_) return;
      reset = reset_requested_;
      reset_requested_ = false;
      if (reset) {
        scene_ = reset_scene_;
        compiled_.reset();
        pending_.reset();
      }
      settings = std::exchange(pending_, std::nullopt);
      single_step_ = step_requested_;
      step_requested_ = false;
      go = playing_ || single_step_;
    }
    if (reset) {
      build();
      continue;
    }
    if (settings && world_ != nullptr) try_apply(std::move(*settings));
    // Woken only to take new settings while paused: no step.
    if (go && world_ != nullptr) advance();
  }
}

void SimThread::build() {
  {
    std::lock_guard lock(mutex_);
    status_.building = true;
    status_.error.reset();
    status_.reset_pending = false;
  }
  world_.reset();  // its memory back before the next one takes as much
  if (!compiled_) {
    auto compiled = compile_scene(scene_, "edited settings");
    if (!compiled) {
      std::lock_guard lock(mutex_);
      status_.building = false;
      status_.error = compiled.error();
      playing_ = false;
      return;
    }
    compiled_ = std::move(*compiled);
  }
  try {
    world_ = std::make_unique<World>(compiled_);
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    status_.building = false;
    status_.error = Error{Error::Kind::invalid_input, "", fmt::format("cannot build the world: {}", e.what())};
    playing_ = false;
    return;
  }
  frame_ = 0;
  busy_seconds_ = 0;
  last_mark_ = Clock::now();
  shown_profile_ = Profile{};
  shown_steps_per_second_ = 0;
  publish(true);
  std::lock_guard lock(mutex_);
  status_.building = false;
}

void SimThread::try_apply(SceneDef settings) {
  {
    std::lock_guard lock(mutex_);
    status_.applying = true;
  }
  std::string refused;
  auto compiled = compile_scene(settings, "edited settings");
  if (!compiled) {
    std::lock_guard lock(mutex_);
    status_.applying = false;
    status_.reset_pending = true;
    status_.notice = "these settings cannot be applied: " + compiled.error().text();
    return;
  }
  try {
    World fresh(*compiled);
    if (Status e = fresh.load_state(world_->save_state())) {
      refused = e->message;
    } else {
      *world_ = std::move(fresh);
      scene_ = std::move(settings);
      compiled_ = std::move(*compiled);
      shown_profile_ = Profile{};
      publish(true);  // a new colour shows while paused too
    }
  } catch (const std::exception& e) {
    refused = e.what();
  }
  std::lock_guard lock(mutex_);
  status_.applying = false;
  if (refused.empty()) {
    status_.notice = fmt::format("settings applied at t = {:.3f} s", world_->time());
  } else {
    status_.reset_pending = true;
    status_.notice = fmt::format("these settings apply on reset (R): the running state {}", refused);
  }
}

void SimThread::advance() {
  const double fps = scene_.output.fps > 0 ? scene_.output.fps : 30.0;
  const double target = static_cast<double>(frame_ + 1) / fps;
  last_mark_ = Clock::now();
  bool stepped = false;
  const auto should_stop = [&] {
    stepped = true;
    publish(false);
    if (single_step_) return true;
    return interrupted();
  };
  const Status failed = world_->advance_to(target, should_stop);
  single_step_ = false;
  std::vector<std::string> warnings = world_->take_warnings();
  const bool reached = world_->time() >= target;
  if (reached) ++frame_;
  {
    std::lock_guard lock(mutex_);
    for (auto& w : warnings) status_.warnings.push_back(std::move(w));
    while (status_.warnings.size() > kWarningsKept) status_.warnings.erase(status_.warnings.begin());
    if (failed) {
      status_.error = *failed;
      playing_ = false;
    } else if (reached && stop_at_frame_ >= 0 && frame_ >= stop_at_frame_) {
      playing_ = false;
    }
  }
  if (stepped || reached) publish(true);
}

void SimThread::publish(bool force) {
  const auto now = Clock::now();
  busy_seconds_ += std::chrono::duration<double>(now - last_mark_).count();
  last_mark_ = now;
  if (busy_seconds_ >= kProfileWindow) {
    shown_profile_ = world_->profile();
    shown_steps_per_second_ = static_cast<double>(shown_profile_.steps) / busy_seconds_;
    world_->reset_profile();
    busy_seconds_ = 0;
  }
  if (!force && std::chrono::duration<double>(now - last_publish_).count() < kPublishInterval) return;
  last_publish_ = now;

  std::shared_ptr<Snapshot> s = out_.acquire();
  fill_particles(world_->particles(), scene_, *s);
  s->time = world_->time();
  s->frame = frame_;
  s->steps = world_->step_count();
  s->last_dt = world_->last_dt();
  geometry_.set_time(s->time);
  s->placements.resize(geometry_.size());
  for (std::size_t c = 0; c < geometry_.size(); ++c) s->placements[c] = geometry_.placement(c);
  // Until a window completes, the timings so far.
  s->profile = shown_profile_.steps > 0 ? shown_profile_ : world_->profile();
  s->steps_per_second = shown_steps_per_second_;
  s->mean_neighbours = world_->mean_neighbours();
  out_.publish(std::move(s));
}

}  // namespace wisp::viewer
