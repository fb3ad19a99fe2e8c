#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "wisp/estimate.h"
#include "wisp/export.h"
#include "wisp/folder_lock.h"
#include "wisp/geometry.h"
#include "wisp/io.h"
#include "wisp/render.h"
#include "wisp/run.h"
#include "wisp/run_folder.h"
#include "wisp/scene_load.h"
#include "wisp/world.h"
#include "resume_check.h"

namespace wisp {
namespace fs = std::filesystem;

std::string frame_file_name(int frame) { return fmt::format("frame_{:05d}.ply", frame); }
std::string preview_file_name(int frame) { return fmt::format("frame_{:05d}.png", frame); }
std::string checkpoint_file_name(int frame) { return fmt::format("checkpoint_{:05d}.wisp", frame); }

void set_threads(int threads) { omp_set_num_threads(threads > 0 ? threads : omp_get_num_procs()); }

namespace {

Status make_dir(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) return Error{Error::Kind::io, p.string(), fmt::format("cannot create folder: {}", ec.message())};
  return std::nullopt;
}

// The frame, preview or checkpoint files in dir, by frame number.
std::vector<std::pair<int, fs::path>> numbered_files(const fs::path& dir) {
  static const std::regex name(R"((frame|checkpoint)_(\d{5,9})\.(ply|png|wisp|vdb|vtp|vtu))");
  std::error_code ec;
  std::vector<std::pair<int, fs::path>> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string f = entry.path().filename().string();
    if (std::regex_match(f, m, name)) found.emplace_back(std::stoi(m[2]), entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

// Files of frames after `after`: an earlier run into the same folder must not
// leave any of them behind to mix with this run's.
void remove_frames_after(const fs::path& dir, int after) {
  std::error_code ec;
  for (const auto& [f, p] : numbered_files(dir)) {
    if (f > after) fs::remove(p, ec);
  }
}

Expected<std::string> read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return Error{Error::Kind::io, p.string(), "cannot be read"};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The newest checkpoint in dir that reads whole, loaded into world; damaged
// ones are passed over with a warning, ones of another scene or version refused.
Expected<int> resume_from(const fs::path& dir, const SceneDef& scene, World& world,
                          const std::function<void(const std::string&)>& warn) {
  const auto found = numbered_files(dir);
  for (auto it = found.rbegin(); it != found.rend(); ++it) {
    auto bytes = read_file(it->second);
    auto cp = bytes ? decode_checkpoint(*bytes, scene_fingerprint(scene), it->second.string())
                    : Expected<Checkpoint>(bytes.error());
    if (!cp && cp.error().kind == Error::Kind::io) {
      warn(cp.error().text() + "; trying the checkpoint before it");
      continue;
    }
    if (!cp) return cp.error();
    if (Status e = world.load_state(cp->state)) return Error{e->kind, it->second.string(), e->message};
    return cp->frame;
  }
  return Error{Error::Kind::invalid_input, dir.parent_path().string(),
               "holds no whole checkpoint to resume from (a run writes them with output.checkpoint_every)"};
}

// Keeps the first `lines` lines of a text file, rewritten whole.
Status keep_lines(const std::string& path, int lines) {
  auto text = read_file(path);
  if (!text) return text.error();
  std::size_t at = 0;
  for (int k = 0; k < lines && at < text->size(); ++k) {
    const auto nl = text->find('\n', at);
    at = nl == std::string::npos ? text->size() : nl + 1;
  }
  return write_file_atomic(path, std::string_view(*text).substr(0, at));
}

// Bytes of one particle in a frame file.
std::size_t ply_row_bytes(const Particles& P) {
  std::size_t n = 0;
  for (const AttrInfo& a : P.attributes()) {
    if (a.exported) n += a.bytes();
  }
  return n;
}

// A run whose time no longer advances would loop for ever: t + dt == t once
// dt is below t's precision, or a step so short no run finishes. Checked
// after every step.
struct StallWatch {
  double last_time = -1;
  std::string why;
  bool stalled(double time, double dt) {
    if (time == last_time) {
      why = fmt::format("the time stopped advancing: t + dt == t at t = {:.6g} s with dt = {:.3g} s", time, dt);
    } else if (dt < kMinTimeStep) {
      why = fmt::format("the time step fell to {:.3g} s at t = {:.6g} s, below the {:.0e} s under which no run "
                        "finishes", dt, time, kMinTimeStep);
    }
    last_time = time;
    return !why.empty();
  }
};

Error stall_error(const SceneDef& scene, const World& world, int frame, const std::string& why) {
  const TimeStepDef& ts = scene.solver.time_step;
  return Error{Error::Kind::diverged, fmt::format("t = {:.6g} s", world.time()),
               fmt::format("the run cannot reach frame {}: {}; {}", frame, why,
                           ts.adaptive ? "something moves far too fast (an emitter's velocity, a collider's motion, or "
                                         "particles thrown apart: lower solver.time_step.max or stiffness)"
                                       : "raise solver.time_step.fixed")};
}

}  // namespace

Expected<RunSummary> run_scene(const SceneDef& scene_in, const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  SceneDef scene = scene_in;
  if (opt.frames) scene.output.frames = *opt.frames;
  set_threads(opt.threads);

  const fs::path dir(opt.out_dir);
  // Nothing is written before the folder is known to hold only wisp's files
  // (or --force), and then only under its lock.
  if (!opt.resume) {
    if (Status e = check_new_run_folder(opt.out_dir, opt.force)) return *e;
  }
  if (Status e = make_dir(dir)) return *e;
  auto lock = FolderLock::take(opt.out_dir);
  if (!lock) return lock.error();
  const fs::path frames_dir = dir / "frames", previews_dir = dir / "previews", checkpoints_dir = dir / "checkpoints";
  // The colliders' deposition maps, one point set a frame, when any takes aerosol.
  const fs::path deposits_dir = dir / "deposits";
  const bool deposits = std::any_of(scene.colliders.begin(), scene.colliders.end(), [](const ColliderDef& c) {
    return c.material.deposition > 0 || (c.material.porosity > 0 && c.material.filtering > 0);
  });
  // Exports for other tools, beside the frames (output.export).
  const ExportDef& exports = scene.output.exports;
  const fs::path vdb_dir = dir / "vdb", vtk_dir = dir / "vtk";
  // Volume renders of the frames (output.render), from the colliders as the
  // scene places them at each frame's time.
  const RenderDef& render = scene.output.render;
  const fs::path render_dir = dir / "render";
  SceneGeometry geometry;
  if (render.enabled) {
    auto g = SceneGeometry::build(scene);
    if (!g) return g.error();
    geometry = std::move(*g);
  }
  // What this run writes, listed in the folder's marker before it is written.
  std::vector<std::string> ours{"stats.jsonl", "scene.resolved.json", "frames/", "previews/", "checkpoints/"};
  if (deposits) ours.emplace_back("deposits/");
  if (render.enabled) ours.emplace_back("render/");
  if (exports.vdb) ours.emplace_back("vdb/");
  if (exports.vtk) ours.emplace_back("vtk/");
  if (Status e = mark_entries(opt.out_dir, ours)) return *e;
  for (const auto& p : {frames_dir, previews_dir}) {
    if (Status e = make_dir(p)) return *e;
  }
  if (deposits) {
    if (Status e = make_dir(deposits_dir)) return *e;
  }
  if (render.enabled) {
    if (Status e = make_dir(render_dir)) return *e;
  }
  // Temporary files a killed run left behind: never whole, so never worth keeping.
  remove_unfinished_files(opt.out_dir, "");
  for (const char* sub : {"frames", "previews", "checkpoints", "deposits", "vdb", "vtk", "render"}) {
    remove_unfinished_files(opt.out_dir, sub);
  }
  const std::string stats_path = (dir / "stats.jsonl").string();

  World world(scene);
  const PreviewRange range = preview_range(scene);
  const int last = scene.output.frames;
  const int every = scene.output.preview_every;
  RunSummary summary;

  // Bytes the last frame's files and checkpoint took, to judge whether the
  // next ones fit.
  std::size_t frame_bytes = 0, checkpoint_bytes = 0;
  // A checkpoint is named by the last frame written before its state: one
  // written when a run is stopped holds a state between that frame and the next.
  auto write_checkpoint = [&](int f) -> Status {
    if (Status e = make_dir(checkpoints_dir)) return e;
    const std::string cp = encode_checkpoint(f, scene_fingerprint(scene), world.save_state());
    checkpoint_bytes = cp.size();
    return write_file_atomic((checkpoints_dir / checkpoint_file_name(f)).string(), cp);
  };
  const std::function<std::size_t(const std::string&)> free_disk =
      opt.free_disk ? opt.free_disk : [](const std::string& p) { return free_disk_bytes(p); };
  auto check_disk = [&](int f) -> Status {
    const std::size_t free = free_disk(dir.string());
    if (free == 0) return std::nullopt;  // cannot be told
    const bool checkpoint_due = scene.output.checkpoint_every > 0 && f % scene.output.checkpoint_every == 0;
    // Twice the last frame (it grows), the checkpoint due, and a stopping checkpoint's room.
    const std::size_t need = 2 * frame_bytes + (checkpoint_due ? checkpoint_bytes : 0) + checkpoint_bytes + (1u << 20);
    if (free >= need) return std::nullopt;
    return Error{Error::Kind::io, dir.string(),
                 fmt::format("the disk is nearly full: {:.1f} MB free, and frame {} needs about {:.1f} MB; the run "
                             "stopped before it with every file whole{}",
                             static_cast<double>(free) / 1e6, f, static_cast<double>(need) / 1e6,
                             scene.output.checkpoint_every > 0
                                 ? "; free some space and continue with --resume"
                                 : "")};
  };
  auto write_files = [&](int f) -> Status {
    const Particles& P = world.particles();
    frame_bytes = P.size() * ply_row_bytes(P) + 4096;
    if (Status e = write_ply((frames_dir / frame_file_name(f)).string(), P)) return e;
    if (deposits) {
      std::vector<std::vector<DepositPoint>> maps;
      for (std::size_t c = 0; c < scene.colliders.size(); ++c) maps.push_back(world.deposits(c));
      if (Status e = write_file_atomic((deposits_dir / frame_file_name(f)).string(), encode_deposits_ply(maps))) return e;
    }
    if (render.enabled && (f % render.every == 0 || f == last)) {
      const Image image = render_particles(P, geometry, scene, render, world.time());
      if (Status e = write_file_atomic((render_dir / render_file_name(f)).string(), encode_png(image))) return e;
    }
    if ((exports.vdb || exports.vtk) && (f % exports.every == 0 || f == last)) {
      if (Status e = export_frame(P, scene, exports, dir.string(), f)) return e;
    }
    if (every > 0 && (f % every == 0 || f == last)) {
      std::vector<std::vector<Vec3>> surfaces;
      for (std::size_t c = 0; c < scene.colliders.size(); ++c) surfaces.push_back(world.collider_surface(c, 64));
      if (Status e = write_preview((previews_dir / preview_file_name(f)).string(), P, scene, range, surfaces)) {
        return e;
      }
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
    if (!scene.colliders.empty()) {
      st.colliders = world.collider_takes();
      st.culling = world.culling();
    }
    st.aerosol = world.aerosol_balance();
    if (scene.solver.pressure_solver == PressureSolver::dfsph && world.step_count() > 0) {
      st.dfsph_iterations =
          static_cast<double>(world.pressure_iterations()) / static_cast<double>(world.step_count());
    }
    if (Status e = append_line(stats_path, stats_json_line(st))) return e;
    ++summary.frames_written;
    if (scene.output.checkpoint_every > 0 && f % scene.output.checkpoint_every == 0) {
      if (Status e = write_checkpoint(f)) return e;
      // The one before stays, for when this one is found damaged.
      std::error_code ec;
      for (const auto& [g, p] : numbered_files(checkpoints_dir)) {
        if (g < f - scene.output.checkpoint_every) fs::remove(p, ec);
      }
    }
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

  int first = 1;
  if (opt.resume) {
    // The frames up to the checkpoint stay; what came after it is made again.
    auto from = resume_from(checkpoints_dir, scene, world, [&](const std::string& w) {
      if (opt.on_warning) opt.on_warning(w);
      summary.warnings.push_back(w);
    });
    if (!from) return from.error();
    // Cut back to fewer frames than it has run, a resume would run nothing
    // and leave the run shortened: refused before anything changes.
    if (*from > last) {
      return Error{Error::Kind::invalid_input, opt.out_dir,
                   fmt::format("its newest checkpoint is of frame {}, past the last frame asked for ({}): a resume "
                               "would run nothing; give --frames {} or more to continue it, or start a new run with "
                               "--out",
                               *from, last, *from + 1)};
    }
    auto kept = check_resume_outputs(opt.out_dir, *from, opt.force, [&](const std::string& w) {
      if (opt.on_warning) opt.on_warning(w);
      summary.warnings.push_back(w);
    });
    if (!kept) return kept.error();
    summary.resumed_from = *from;
    first = *from + 1;
    remove_frames_after(frames_dir, *from);
    remove_frames_after(previews_dir, *from);
    remove_frames_after(deposits_dir, *from);
    remove_frames_after(checkpoints_dir, *from);
    remove_frames_after(vdb_dir, *from);
    remove_frames_after(vtk_dir, *from);
    remove_frames_after(render_dir, *from);
    if (!fs::exists(stats_path)) {
      if (Status e = write_file_atomic(stats_path, "")) return *e;
    }
    if (Status e = keep_lines(stats_path, *kept)) return *e;
    if (Status e = write_file_atomic((dir / "scene.resolved.json").string(), scene_to_json(scene))) return *e;
  } else {
    // An earlier run in this folder stays whole until this run has its frame
    // 0; then all of it is replaced.
    const bool earlier = fs::exists(stats_path);
    if (Status e = write_files(0)) return *e;
    if (earlier) {
      const std::string note = fmt::format("{} held an earlier run; this run replaces it (use --resume to continue "
                                           "a run instead)", dir.string());
      if (opt.on_warning) opt.on_warning(note);
      summary.warnings.push_back(note);
    }
    remove_frames_after(frames_dir, 0);
    remove_frames_after(previews_dir, 0);
    remove_frames_after(deposits_dir, 0);
    remove_frames_after(vdb_dir, 0);
    remove_frames_after(vtk_dir, 0);
    remove_frames_after(render_dir, 0);
    if (every == 0) {
      std::error_code ec;
      fs::remove(previews_dir / preview_file_name(0), ec);
    }
    // Only files wisp names, in the folders its marker lists: a person's own
    // files there, and the folders holding them, stay.
    remove_wisp_files(opt.out_dir, "checkpoints");
    if (!deposits) remove_wisp_files(opt.out_dir, "deposits");
    if (!exports.vdb) remove_wisp_files(opt.out_dir, "vdb");
    if (!exports.vtk) remove_wisp_files(opt.out_dir, "vtk");
    if (!render.enabled) remove_wisp_files(opt.out_dir, "render");
    if (Status e = prune_marker(opt.out_dir, ours)) return *e;
    if (Status e = write_file_atomic((dir / "scene.resolved.json").string(), scene_to_json(scene))) return *e;
    if (Status e = write_file_atomic(stats_path, "")) return *e;
    if (Status e = write_stats(0)) return *e;
  }

  int signal = 0;
  StallWatch stall;
  const std::function<bool()> should_stop = [&] {
    if (stall.stalled(world.time(), world.last_dt())) return true;
    signal = opt.stop_requested ? opt.stop_requested() : 0;
    return signal != 0;
  };
  for (int f = first; f <= last; ++f) {
    // Frame times from the frame number, not by adding 1/fps, so they are exact.
    const double t = f / static_cast<double>(scene.output.fps);
    if (Status e = world.advance_to(t, should_stop)) return *e;
    if (!stall.why.empty()) return stall_error(scene, world, f, stall.why);
    if (world.time() < t) {
      if (Status e = write_checkpoint(f - 1)) return *e;
      summary.stopped_by = signal;
      summary.stopped_at = world.time();
      break;
    }
    if (Status e = check_disk(f)) {
      // A checkpoint of this moment, when there is one to continue from.
      if (scene.output.checkpoint_every > 0) (void)write_checkpoint(f - 1);
      return *e;
    }
    if (Status e = write_files(f)) return *e;
    if (Status e = write_stats(f)) return *e;
  }
  // The video of every frame rendered into the folder, this run's and, when
  // it was resumed, the earlier part's.
  if (render.enabled && !render.video.empty() && summary.stopped_by == 0) {
    std::vector<int> rendered;
    for (const auto& [f, p] : numbered_files(render_dir)) rendered.push_back(f);
    auto video = make_video(render_dir.string(), rendered, scene.output.fps / static_cast<float>(render.every),
                            render.video, slug(scene.name));
    if (!video) return video.error();
    if (!video->warning.empty()) {
      if (opt.on_warning) opt.on_warning(video->warning);
      summary.warnings.push_back(video->warning);
    }
  }
  summary.steps = world.step_count();
  summary.profile = world.profile();
  summary.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  return summary;
}

}  // namespace wisp
