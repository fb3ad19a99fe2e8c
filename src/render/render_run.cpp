// A finished run's frames to PNGs: each frame read back, splatted, rendered
// and written whole, one after another (the threads work within a frame, so
// one frame's grid is in memory at a time), then the video.
#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "wisp/io.h"
#include "wisp/render.h"
#include "wisp/volume.h"
#include "wisp/run.h"
#include "wisp/scene_load.h"

namespace wisp {

std::string render_file_name(int frame) { return fmt::format("frame_{:05d}.png", frame); }

std::vector<int> select_frames(const std::vector<int>& available, int every, int first, int last) {
  std::vector<int> in_range;
  for (const int f : available) {
    if (f >= first && f <= last) in_range.push_back(f);
  }
  std::vector<int> out;
  for (std::size_t i = 0; i < in_range.size(); ++i) {
    const int f = in_range[i];
    if ((every > 0 && f % every == 0) || i + 1 == in_range.size()) out.push_back(f);
  }
  return out;
}

Expected<RenderRunSummary> render_run(const RunFolder& run, const RenderDef& render, const std::string& out_dir,
                                      const RenderRunOptions& options) {
  if (Status e = validate_render(render)) return *e;
  RenderRunSummary summary;
  summary.frames = select_frames(run.frames, render.every, options.first, options.last);
  if (summary.frames.empty()) {
    return Error{Error::Kind::invalid_input, run.dir,
                 run.frames.empty() ? std::string("the run has no frames")
                                    : fmt::format("no frames between {} and {}: the run has frames {} to {}",
                                                  options.first, options.last, run.frames.front(), run.frames.back())};
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec || !std::filesystem::is_directory(out_dir)) {
    return Error{Error::Kind::io, out_dir, "cannot create the output folder: " + (ec ? ec.message() : "not a folder")};
  }
  SceneGeometry geometry(*run.compiled);
  if (options.threads > 0) set_threads(options.threads);

  using clock = std::chrono::steady_clock;
  const auto all_start = clock::now();
  int done = 0;
  for (const int frame : summary.frames) {
    const auto start = clock::now();
    auto particles = read_frame(run.frame_path(frame));
    if (!particles) return particles.error();
    if (visible_aerosol_mass(*particles, run.scene) <= 0) ++summary.empty_frames;
    const Image img = render_particles(*particles, geometry, run.scene, render, run.frame_time(frame), options.threads);
    const std::string path = (std::filesystem::path(out_dir) / render_file_name(frame)).string();
    if (Status e = write_png(path, img)) return *e;
    ++done;
    if (options.on_frame) {
      RenderFrameProgress p;
      p.frame = frame;
      p.done = done;
      p.total = static_cast<int>(summary.frames.size());
      p.seconds = std::chrono::duration<double>(clock::now() - start).count();
      p.path = path;
      options.on_frame(p);
    }
  }
  summary.seconds = std::chrono::duration<double>(clock::now() - all_start).count();
  summary.mean_seconds = summary.seconds / static_cast<double>(summary.frames.size());
  if (!render.video.empty()) {
    // Every Nth frame at 1/N of the run's rate keeps the video in real time.
    const double fps = static_cast<double>(run.scene.output.fps) / render.every;
    auto video = make_video(out_dir, summary.frames, fps, render.video, slug(run.scene.name));
    if (!video) return video.error();
    summary.video = *video;
  }
  return summary;
}

}  // namespace wisp
