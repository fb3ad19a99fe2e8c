#include "viewer/app.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <utility>

#include "viewer/gl_util.h"
#include "viewer/layout.h"
#include "viewer/screenshot.h"
#include "viewer/settings.h"

namespace wisp::viewer {
namespace {

// Drawn frames a headless run waits once its snapshot is on screen: the
// panel lays out windows and tables over its first frames.
constexpr uint64_t kSettleFrames = 3;
// How fast the camera turns in a benchmark, so that sorting is measured too.
constexpr double kBenchmarkTurn = 0.4;  // rad/s

ViewSettings initial_view(const ViewOptions& o, const SceneDef& scene) {
  ViewSettings v;
  v.color = o.color.value_or(scene.output.preview_color == PreviewColor::composition ? "composition" : "temperature");
  v.blend = o.blend;
  // Added light saturates where sprites pile up along the line of sight:
  // a fainter start keeps a dense ball from reading as a white disc.
  if (v.blend == Blend::additive) v.opacity = 0.08f;
  return v;
}

}  // namespace

App::App(const ViewOptions& options, std::shared_ptr<const CompiledScene> scene, SceneGeometry geometry,
         Graphics graphics)
    : options_(options), base_(scene->def()), latest_sent_(scene->def()), gfx_(std::move(graphics)) {
  SimOptions so;
  // By default every core but one: the one left draws, and a step's
  // threads spinning on every core would starve it.
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  so.threads = options.threads > 0 ? options.threads : std::max(cores - 1, 1);
  const bool headless = !options.screenshot.empty();
  so.playing = headless || !options.paused;
  so.stop_at_frame = headless ? options.frames : -1;
  sim_ = std::make_unique<SimThread>(std::move(scene), std::move(geometry), channel_, so);
  panel_ = std::make_unique<Panel>(base_, true);
  init_view();
}

App::App(const ViewOptions& options, RunFolder run, SceneGeometry geometry, Graphics graphics)
    : options_(options), base_(run.scene), latest_sent_(run.scene), gfx_(std::move(graphics)) {
  const std::size_t count = run.frames.size();
  target_index_ = count == 0 ? 0 : std::min(static_cast<std::size_t>(std::max(options.frames, 0)), count - 1);
  playing_ = options.screenshot.empty() && !options.paused;
  playback_ = std::make_unique<Playback>(std::move(run), std::move(geometry), channel_);
  playback_->request(options.screenshot.empty() ? 0 : target_index_);
  panel_ = std::make_unique<Panel>(base_, false);
  init_view();
}

App::~App() = default;

void App::init_view() {
  view_ = initial_view(options_, base_);
  gfx_.window->framebuffer_size(fb_width_, fb_height_);
  const Viewport vp = scene_viewport(fb_width_, fb_height_, gfx_.window->content_scale());
  const DomainDef& d = base_.domain;
  if (options_.camera) {
    camera_ = camera_looking(options_.camera->eye, options_.camera->target, 0.5f * length(d.max - d.min));
  } else {
    camera_ = domain_camera(d.min, d.max, vp.aspect());
  }
  gfx_.box->set_box(d.min, d.max);
}

bool App::take_snapshot() {
  auto latest = channel_.latest();
  const bool fresh = latest != nullptr && (shown_ == nullptr || latest->serial != shown_->serial);
  if (fresh) shown_ = std::move(latest);
  if (shown_ != nullptr && (fresh || colored_as_ != view_.color || colored_air_ != view_.show_air)) {
    particle_colors(*shown_, view_.color, rgba_, legend_);
    // Air mode's air is the medium: drawn only when asked for (fully transparent otherwise).
    if (!view_.show_air) {
      for (std::size_t i = 0; i < shown_->air.size() && i < rgba_.size(); ++i) {
        if (shown_->air[i] != 0) rgba_[i] &= 0x00ffffffu;
      }
    }
    gfx_.particles->upload(shown_->position, rgba_);
    colored_as_ = view_.color;
    colored_air_ = view_.show_air;
    order_stale_ = true;
  }
  return fresh;
}

void App::advance_playback(double dt) {
  if (!playing_ || playback_->frame_count() == 0) return;
  playback_clock_ += dt;
  const double interval = 1.0 / std::max(static_cast<double>(base_.output.fps), 1e-3);
  // One frame further once its time has come and the last one is on screen:
  // every frame is shown, as fast as they can be read.
  const auto asked = playback_->requested();
  if (playback_clock_ < interval || playback_->shown() != static_cast<long>(asked)) return;
  playback_clock_ = 0;
  playback_->request(asked + 1 < playback_->frame_count() ? asked + 1 : 0);
}

void App::act(const PanelActions& a) {
  if (a.frame_smoke && shown_ != nullptr && shown_->count > 0) {
    const float pad = base_.solver.particle_spacing;
    frame_box(camera_, shown_->lo - Vec3{pad, pad, pad}, shown_->hi + Vec3{pad, pad, pad},
              scene_viewport(fb_width_, fb_height_, gfx_.window->content_scale()).aspect());
  }
  if (sim_ != nullptr) {
    if (a.play_pause) sim_->set_playing(!sim_status_.playing);
    if (a.step) sim_->step_once();
    if (a.reset) {
      sim_->reset();
      base_ = latest_sent_;
      gfx_.box->set_box(base_.domain.min, base_.domain.max);
    }
    return;
  }
  if (a.play_pause) playing_ = !playing_;
  if (a.seek) {
    playing_ = false;
    playback_->request(*a.seek);
  }
  if (a.step) {  // one frame on, in playback
    playing_ = false;
    const auto next = playback_->requested() + 1;
    playback_->request(next < playback_->frame_count() ? next : 0);
  }
}

void App::apply_edits() {
  if (sim_ == nullptr) return;
  auto settings = panel_->take_settings();
  if (!settings) return;
  const bool structural = structural_change(base_, *settings);
  latest_sent_ = *settings;
  sim_->apply(std::move(*settings), structural);
}

void App::draw_scene(const Viewport& vp, int fb_width, int fb_height) {
  glViewport(0, 0, fb_width, fb_height);
  glClearColor(kBackground.r / 255.0f, kBackground.g / 255.0f, kBackground.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // GL counts viewport rows from the bottom.
  glViewport(vp.x, fb_height - vp.y - vp.height, vp.width, vp.height);
  const Mat4 view = camera_.view(), projection = camera_.projection(vp.aspect());
  const Mat4 view_projection = projection * view;
  gfx_.box->draw(view_projection);
  const Snapshot* snap = shown_.get();
  if (snap == nullptr) {
    gfx_.surfaces->draw(view_projection, {});  // at rest until the first state
    glViewport(0, 0, fb_width, fb_height);
    return;
  }
  gfx_.surfaces->draw(view_projection, snap->placements);
  const Vec3 eye = camera_.eye(), forward = -camera_.direction();
  if (view_.blend == Blend::alpha && (order_stale_ || eye != sorted_eye_ || forward != sorted_forward_)) {
    gfx_.particles->upload_order(sorter_.sort(snap->position, eye, forward));
    sorted_eye_ = eye;
    sorted_forward_ = forward;
    order_stale_ = false;
  }
  ParticleDraw d;
  d.view = view;
  d.projection = projection;
  d.viewport = vp;
  d.world_size = base_.solver.particle_spacing * view_.size;
  d.opacity = view_.opacity;
  d.blend = view_.blend;
  gfx_.particles->draw(d);
  glViewport(0, 0, fb_width, fb_height);
}

void App::save_numbered_screenshot(int fb_width, int fb_height) {
  const std::string path = next_free_name(".", "wisp_screenshot_", 3);
  if (Status e = save_screenshot(path, fb_width, fb_height)) {
    panel_->tell("screenshot not saved: " + e->text(), true);
    return;
  }
  std::error_code ec;
  const auto where = std::filesystem::absolute(path, ec);
  panel_->tell("screenshot saved to " + (ec ? path : where.lexically_normal().string()), false);
}

void App::record_frame(int fb_width, int fb_height) {
  if (!panel_->recording()) {
    was_recording_ = false;
    return;
  }
  if (!was_recording_) recorded_ = 0;  // each recording starts at frame_00000
  was_recording_ = true;
  if (shown_ == nullptr || shown_->serial == recorded_serial_) return;
  recorded_serial_ = shown_->serial;
  const std::string path = fmt::format("{}/frame_{:05d}.png", panel_->recording_folder(), recorded_);
  if (Status e = save_screenshot(path, fb_width, fb_height)) {
    panel_->stop_recording("recording stopped: " + e->text());
    return;
  }
  ++recorded_;
}

Expected<bool> App::target_shown() const {
  if (sim_ != nullptr) {
    if (sim_status_.error) return *sim_status_.error;
    return shown_ != nullptr && shown_->frame >= options_.frames && !sim_status_.playing;
  }
  if (playback_->frame_count() == 0) return Error{Error::Kind::invalid_input, options_.input, "the run has no frames"};
  const std::string why = playback_->error();
  if (!why.empty() && playback_->shown() != static_cast<long>(target_index_)) {
    return Error{Error::Kind::io, "", why};
  }
  return shown_ != nullptr && playback_->shown() == static_cast<long>(target_index_) &&
         shown_->frame == playback_->run().frames[target_index_];
}

ViewReport App::report() const {
  ViewReport r;
  r.particles = shown_ != nullptr ? shown_->count : 0;
  r.frames_drawn = bench_start_ ? bench_frames_ : frames_drawn_;
  r.seconds = bench_seconds_;
  r.fps = bench_seconds_ > 0 ? static_cast<double>(bench_frames_) / bench_seconds_ : draw_fps_;
  r.shown_frame = shown_ != nullptr ? shown_->frame : 0;
  r.width = fb_width_;
  r.height = fb_height_;
  r.simulating = sim_ != nullptr && sim_status_.playing;
  return r;
}

Expected<ViewReport> App::run() {
  const bool headless = !options_.screenshot.empty();
  const bool benchmark = options_.benchmark_seconds > 0;
  // Benchmarks and headless runs measure or finish as fast as the machine can draw.
  gfx_.window->set_vsync(!headless && !benchmark);
  uint64_t settled = 0;
  auto last = Clock::now();
  fps_start_ = last;
  while (!gfx_.window->should_close()) {
    glfwPollEvents();
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    gfx_.window->framebuffer_size(fb_width_, fb_height_);
    const float scale = gfx_.window->content_scale();
    const Viewport vp = scene_viewport(fb_width_, fb_height_, scale);

    gfx_.gui->begin_frame();
    if (sim_ != nullptr) sim_status_ = sim_->status();
    take_snapshot();
    if (playback_ != nullptr) advance_playback(dt);
    const KeyActions keys = read_keys();
    drive_camera(camera_, vp, scale);
    if (benchmark && bench_start_) camera_.yaw += static_cast<float>(kBenchmarkTurn * dt);

    PanelInput in;
    in.snapshot = shown_.get();
    in.sim = sim_ != nullptr ? &sim_status_ : nullptr;
    if (playback_ != nullptr) {
      in.frames = &playback_->run().frames;
      in.frame_index = playback_->requested();
      in.playing = playing_;
      in.playback_error = playback_->error();
    }
    in.draw_fps = draw_fps_;
    in.legend = legend_;
    PanelActions a = panel_->draw(in, view_);
    a.play_pause |= keys.play_pause;
    a.step |= keys.step;
    a.reset |= keys.reset;
    a.frame_smoke |= keys.frame_smoke;
    a.screenshot |= keys.screenshot;
    if (!headless) act(a);
    apply_edits();

    draw_scene(vp, fb_width_, fb_height_);
    gfx_.gui->end_frame();
    if (auto e = gl_check("drawing a frame"); e && !gl_error_told_) {
      // Told once: the same fault would repeat every frame.
      std::fprintf(stderr, "wisp: warning: %s\n", e->text().c_str());
      panel_->tell(e->text(), true);
      gl_error_told_ = true;
    }
    if (a.screenshot && !headless) save_numbered_screenshot(fb_width_, fb_height_);
    record_frame(fb_width_, fb_height_);

    ++frames_drawn_;
    ++fps_frames_;
    const double fps_window = std::chrono::duration<double>(now - fps_start_).count();
    if (fps_window >= 0.5) {
      draw_fps_ = static_cast<double>(fps_frames_) / fps_window;
      fps_frames_ = 0;
      fps_start_ = now;
    }

    if (headless) {
      auto ready = target_shown();
      if (!ready) return ready.error();
      settled = *ready ? settled + 1 : 0;
      if (settled >= kSettleFrames) {
        if (Status e = save_screenshot(options_.screenshot, fb_width_, fb_height_)) return *e;
        return report();
      }
    }
    if (benchmark && shown_ != nullptr) {
      if (!bench_start_) {
        bench_start_ = Clock::now();  // from the first frame with particles: loading is not drawing
      } else {
        ++bench_frames_;
        bench_seconds_ = std::chrono::duration<double>(Clock::now() - *bench_start_).count();
        if (bench_seconds_ >= options_.benchmark_seconds) return report();
      }
    }
    gfx_.window->swap();
  }
  return report();
}

}  // namespace wisp::viewer
