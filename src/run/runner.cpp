#include <omp.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <vector>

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

// Frame and preview files other than frame 0's: an earlier run into the same
// folder must not leave any of them behind to mix with this run's.
void remove_earlier_frames(const fs::path& dir) {
  static const std::regex name(R"(frame_(\d{5,9})\.(ply|png))");
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string f = entry.path().filename().string();
    if (std::regex_match(f, m, name) && std::stoi(m[1]) != 0) stale.push_back(entry.path());
  }
  for (const auto& p : stale) fs::remove(p, ec);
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

  World world(scene);
  const PreviewRange range = preview_range(scene);
  const int last = scene.output.frames;
  const int every = scene.output.preview_every;
  RunSummary summary;

  auto write_files = [&](int f) -> Status {
    const Particles& P = world.particles();
    if (Status e = write_ply((frames_dir / frame_file_name(f)).string(), P)) return e;
    if (every > 0 && (f % every == 0 || f == last)) {
      if (Status e = write_preview((previews_dir / preview_file_name(f)).string(), P, scene, range)) return e;
    }
    return std::nullopt;
  };
  auto write_stats = [&](int f) -> Status {
    const Particles& P = world.particles();
    FrameStats st = measure(P, scene);
    st.frame = f;
    st.time = world.time();
    st.steps = world.step_count();
    st.dt = world.last_dt();
    st.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
    if (scene.solver.pressure_solver == PressureSolver::dfsph && world.step_count() > 0) {
      st.dfsph_iterations =
          static_cast<double>(world.pressure_iterations()) / static_cast<double>(world.step_count());
    }
    if (Status e = append_line(stats_path, stats_json_line(st))) return e;
    ++summary.frames_written;
    for (std::string& w : world.take_warnings()) {
      if (opt.on_warning) opt.on_warning(w);
      summary.warnings.push_back(std::move(w));
    }
    if (opt.on_frame) {
      opt.on_frame({f, last, world.time(), last / static_cast<double>(scene.output.fps), P.size(),
                    world.step_count(), st.wall_seconds});
    }
    return std::nullopt;
  };

  // An earlier run in this folder stays whole until this run has its frame 0;
  // then all of it is replaced.
  if (Status e = write_files(0)) return *e;
  remove_earlier_frames(frames_dir);
  remove_earlier_frames(previews_dir);
  if (every == 0) {
    std::error_code ec;
    fs::remove(previews_dir / preview_file_name(0), ec);
  }
  if (Status e = write_file_atomic((dir / "scene.resolved.json").string(), scene_to_json(scene))) return *e;
  if (Status e = write_file_atomic(stats_path, "")) return *e;
  if (Status e = write_stats(0)) return *e;

  for (int f = 1; f <= last; ++f) {
    // Frame times from the frame number, not by adding 1/fps, so they are exact.
    if (Status e = world.advance_to(f / static_cast<double>(scene.output.fps))) return *e;
    if (Status e = write_files(f)) return *e;
    if (Status e = write_stats(f)) return *e;
  }
  summary.steps = world.step_count();
  summary.profile = world.profile();
  summary.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  return summary;
}

}  // namespace wisp
