#include <omp.h>

#include <chrono>
#include <filesystem>
#include <regex>

#include <fmt/format.h>

#include "wisp/io.h"
#include "wisp/run.h"
#include "wisp/scene_load.h"
#include "wisp/world.h"

namespace wisp {
namespace fs = std::filesystem;

std::string frame_file_name(int frame) { return fmt::format("frame_{:05d}.ply", frame); }
std::string preview_file_name(int frame) { return fmt::format("frame_{:05d}.png", frame); }

void set_threads(int threads) { omp_set_num_threads(threads > 0 ? threads : omp_get_num_procs()); }

namespace {

Status make_dir(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) return Error{Error::Kind::io, p.string(), fmt::format("cannot create folder: {}", ec.message())};
  return std::nullopt;
}

// Frames and previews of an earlier run into the same folder that this run
// will not overwrite would mix two runs; `ours` says which numbers it writes.
template <class Ours>
void remove_stale(const fs::path& dir, Ours ours) {
  static const std::regex name(R"(frame_(\d{5,})\.(ply|png))");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string f = entry.path().filename().string();
    if (std::regex_match(f, m, name) && !ours(std::stoi(m[1]))) fs::remove(entry.path(), ec);
  }
}

}  // namespace

Expected<RunSummary> run_scene(const SceneDef& scene_in, const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  SceneDef scene = scene_in;
  if (opt.frames) scene.output.frames = *opt.frames;
  set_threads(opt.threads);

  const fs::path dir(opt.out_dir);
  const fs::path frames_dir = dir / "frames", previews_dir = dir / "previews";
  for (const auto& p : {dir, frames_dir, previews_dir}) {
    if (Status e = make_dir(p)) return *e;
  }
  const std::string stats_path = (dir / "stats.jsonl").string();
  if (Status e = write_file_atomic((dir / "scene.resolved.json").string(), scene_to_json(scene))) return *e;
  if (Status e = write_file_atomic(stats_path, "")) return *e;

  World world(scene);
  const PreviewRange range = preview_range(scene);
  const int last = scene.output.frames;
  const int every = scene.output.preview_every;
  RunSummary summary;

  auto is_frame = [last](int f) { return f <= last; };
  auto is_preview = [last, every](int f) { return every > 0 && f <= last && (f % every == 0 || f == last); };

  auto write_frame = [&](int f) -> Status {
    const Particles& P = world.particles();
    if (Status e = write_ply((frames_dir / frame_file_name(f)).string(), P)) return e;
    if (is_preview(f)) {
      if (Status e = write_preview((previews_dir / preview_file_name(f)).string(), P, scene, range)) return e;
    }
    FrameStats st = measure(P, scene);
    st.frame = f;
    st.time = world.time();
    st.steps = world.step_count();
    st.dt = world.last_dt();
    st.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
    if (Status e = append_line(stats_path, stats_json_line(st))) return e;
    ++summary.frames_written;
    if (opt.on_frame) {
      opt.on_frame({f, last, world.time(), last / static_cast<double>(scene.output.fps), P.size(),
                    world.step_count(), st.wall_seconds});
    }
    return std::nullopt;
  };

  if (Status e = write_frame(0)) return *e;
  // Only once this run has its first frame, so a run that fails to start
  // leaves the earlier one whole.
  remove_stale(frames_dir, is_frame);
  remove_stale(previews_dir, is_preview);
  for (int f = 1; f <= last; ++f) {
    // Frame times from the frame number, not by adding 1/fps, so they are exact.
    if (Status e = world.advance_to(f / static_cast<double>(scene.output.fps))) return *e;
    if (Status e = write_frame(f)) return *e;
  }
  summary.steps = world.step_count();
  summary.profile = world.profile();
  summary.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  return summary;
}

}  // namespace wisp
