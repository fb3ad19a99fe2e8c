#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "wisp/estimate.h"
#include "wisp/folder_lock.h"
#include "wisp/geometry.h"
#include "wisp/io.h"
#include "wisp/run.h"
#include "wisp/run_folder.h"
#include "wisp/scene_load.h"
#include "wisp/world.h"
#include "run/outputs.h"
#include "run/resume_check.h"
#include "run/run_loop.h"
#include "sim/partition.h"

namespace wisp {
namespace fs = std::filesystem;

std::string frame_file_name(int frame) { return fmt::format("frame_{:05d}.ply", frame); }
std::string preview_file_name(int frame) { return fmt::format("frame_{:05d}.png", frame); }
std::string checkpoint_file_name(int frame) { return fmt::format("checkpoint_{:05d}.wisp", frame); }

void set_threads(int threads) { omp_set_num_threads(threads > 0 ? threads : omp_get_num_procs()); }

namespace {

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

// stats.jsonl's line of frame f from its particle figures; `solves` is what
// the dfsph solves did since the last frame.
FrameStats frame_stats(FrameStats st, const World& world, const SolverStats& solves, int f, double wall_seconds) {
  const SceneDef& scene = world.scene();
  st.frame = f;
  st.time = world.time();
  st.steps = world.step_count();
  st.dt = world.last_dt();
  st.wall_seconds = wall_seconds;
  if (!scene.colliders.empty()) {
    st.colliders = world.collider_takes();
    st.culling = world.culling();
  }
  const double airborne = st.aerosol.airborne;  // the particles'
  st.aerosol = world.aerosol_ledger();
  st.aerosol.airborne = airborne;
  if (scene.solver.pressure_solver == PressureSolver::dfsph && world.step_count() > 0) {
    st.dfsph_iterations = static_cast<double>(world.pressure_iterations()) / static_cast<double>(world.step_count());
  }
  if (solves.steps > 0) {
    const auto steps = static_cast<double>(solves.steps);
    st.dfsph_divergence_iterations = static_cast<double>(solves.divergence_iterations) / steps;
    st.dfsph_density_iterations = static_cast<double>(solves.density_iterations) / steps;
    st.dfsph_density_error = solves.density_error / steps;
  }
  return st;
}

}  // namespace

std::shared_ptr<const CompiledScene> with_frames(std::shared_ptr<const CompiledScene> scene,
                                                 const std::optional<int>& frames) {
  if (!frames) return scene;
  OutputDef output = scene->def().output;
  output.frames = *frames;
  return scene->with_output(output);
}

Error stall_error(const SceneDef& scene, double time, int frame, const std::string& why) {
  const TimeStepDef& ts = scene.solver.time_step;
  return Error{Error::Kind::diverged, fmt::format("t = {:.6g} s", time),
               fmt::format("the run cannot reach frame {}: {}; {}", frame, why,
                           ts.adaptive ? "something moves far too fast (an emitter's velocity, a collider's motion, or "
                                         "particles thrown apart: lower solver.time_step.max or stiffness)"
                                       : "raise solver.time_step.fixed")};
}

namespace {

// A spread run's other processes follow the first through its start: the
// folder ready, the world built (by all), frame 0's files (written with
// all), then the first frame to step to. Whatever stage the first fails at,
// they hear it there.
struct StartGate {
  RunPeers* peers = nullptr;
  enum class Stage { folder, frame_zero, start, running } stage = Stage::folder;
  void ready() {
    if (peers) peers->ready(std::nullopt);
    stage = Stage::frame_zero;
  }
  void frame_zero_written() {
    if (peers) peers->frame_written(std::nullopt);
    stage = Stage::start;
  }
  void tell(const Status& status, int first_frame, World* resumed) {
    if (peers) {
      switch (stage) {
        case Stage::folder: peers->ready(status); break;
        case Stage::frame_zero: peers->frame_written(status); break;
        case Stage::start: peers->started(status, first_frame, resumed); break;
        case Stage::running: break;
      }
    }
    stage = Stage::running;
  }
};

Expected<RunSummary> run_here(std::shared_ptr<const CompiledScene> compiled, const RunOptions& opt, StartGate& gate);

}  // namespace

Status refuse_spread(const SceneDef& scene) {
  if (scene.ambient.air_band > 0) {
    return Error{Error::Kind::invalid_input, "/ambient/air_band",
                 "a band of air round the smoke is not followed over several processes yet; run on one process, "
                 "or remove the key to fill the domain"};
  }
  return std::nullopt;
}

Expected<RunSummary> run_scene(std::shared_ptr<const CompiledScene> compiled, const RunOptions& opt) {
  StartGate gate{opt.peers};
  auto result = run_here(std::move(compiled), opt, gate);
  if (!result) gate.tell(result.error(), 0, nullptr);
  return result;
}

namespace {

Expected<RunSummary> run_here(std::shared_ptr<const CompiledScene> compiled, const RunOptions& opt, StartGate& gate) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  compiled = with_frames(std::move(compiled), opt.frames);
  const SceneDef& scene = compiled->def();
  set_threads(opt.threads);
  if (opt.peers) {
    if (Status e = refuse_spread(scene)) return *e;
  }

  const fs::path dir(opt.out_dir);
  // Nothing is written before the folder is known to hold only wisp's files
  // (or --force), and then only under its lock.
  if (!opt.resume) {
    if (Status e = check_new_run_folder(opt.out_dir, opt.force)) return *e;
  }
  if (Status e = make_dir(dir)) return *e;
  auto lock = FolderLock::take(opt.out_dir);
  if (!lock) return lock.error();
  SceneGeometry geometry;
  if (scene.output.render.enabled) geometry = SceneGeometry(*compiled);
  gate.ready();
  World world(compiled, opt.peers ? opt.peers->partition() : nullptr);
  OutputContext out{scene, world, geometry, dir};
  out.peers = opt.peers;
  const std::vector<Output> outputs = scene_outputs(out);
  // What this run writes, listed in the folder's marker before it is written.
  std::vector<std::string> ours{"stats.jsonl", "scene.resolved.json"};
  for (std::string& e : output_entries(outputs)) ours.push_back(std::move(e));
  if (Status e = mark_entries(opt.out_dir, ours)) return *e;
  if (Status e = make_output_folders(outputs, dir)) return *e;
  // Temporary files a killed run left behind: never whole, so never worth keeping.
  remove_unfinished_files(opt.out_dir, "");
  remove_unfinished_outputs(outputs, dir);
  const std::string stats_path = (dir / "stats.jsonl").string();

  const int last = scene.output.frames;
  RunSummary summary;
  auto warn = [&](const std::string& w) {
    if (opt.on_warning) opt.on_warning(w);
    summary.warnings.push_back(w);
  };
  const std::function<std::size_t(const std::string&)> free_disk =
      opt.free_disk ? opt.free_disk : [](const std::string& p) { return free_disk_bytes(p); };
  auto check_disk = [&](int f) -> Status {
    const std::size_t free = free_disk(dir.string());
    if (free == 0) return std::nullopt;  // cannot be told
    const bool checkpoint_due = scene.output.checkpoint_every > 0 && f % scene.output.checkpoint_every == 0;
    // Twice the last frame (it grows), the checkpoint due, and a stopping checkpoint's room.
    const std::size_t need =
        2 * out.frame_bytes + (checkpoint_due ? out.checkpoint_bytes : 0) + out.checkpoint_bytes + (1u << 20);
    if (free >= need) return std::nullopt;
    return Error{Error::Kind::io, dir.string(),
                 fmt::format("the disk is nearly full: {:.1f} MB free, and frame {} needs about {:.1f} MB; the run "
                             "stopped before it with every file whole{}",
                             static_cast<double>(free) / 1e6, f, static_cast<double>(need) / 1e6,
                             scene.output.checkpoint_every > 0
                                 ? "; free some space and continue with --resume"
                                 : "")};
  };
  // The outputs due at frame f: those written with its files, or those
  // written after its stats line.
  auto write_outputs = [&](int f, bool after_stats) -> Status {
    for (const Output& o : outputs) {
      if (o.after_stats != after_stats || !o.due(f, last)) continue;
      if (Status e = o.write(f)) return e;
    }
    return std::nullopt;
  };
  // The frame's stats line, then what is written after it, then the
  // warnings and the progress.
  auto write_stats = [&](int f) -> Status {
    const FrameStats st = frame_stats(opt.peers ? opt.peers->measure(world) : measure(world.particles(), scene),
                                      world, world.take_solver_stats(), f,
                                      std::chrono::duration<double>(clock::now() - t0).count());
    if (Status e = append_line(stats_path, stats_json_line(st))) return e;
    ++summary.frames_written;
    if (Status e = write_outputs(f, true)) return e;
    for (const std::string& w : world.take_warnings()) warn(w);
    if (opt.on_frame) {
      opt.on_frame({f, last, world.time(), last / static_cast<double>(scene.output.fps), st.particles,
                    world.step_count(), st.wall_seconds});
    }
    return std::nullopt;
  };

  int first = 1;
  const fs::path checkpoints_dir = dir / "checkpoints";
  if (opt.resume) {
    // The frames up to the checkpoint stay; what came after it is made again.
    auto from = resume_from(checkpoints_dir, scene, world, warn);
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
    auto kept = check_resume_outputs(opt.out_dir, *from, opt.force, warn);
    if (!kept) return kept.error();
    summary.resumed_from = *from;
    first = *from + 1;
    remove_outputs_after(outputs, dir, *from);
    if (!fs::exists(stats_path)) {
      if (Status e = write_file_atomic(stats_path, "")) return *e;
    }
    if (Status e = keep_lines(stats_path, *kept)) return *e;
    if (Status e = write_file_atomic((dir / "scene.resolved.json").string(), scene_to_json(scene))) return *e;
  } else {
    // An earlier run in this folder stays whole until this run has its frame
    // 0; then all of it is replaced.
    const bool earlier = fs::exists(stats_path);
    // Spread over processes, frame 0's particles are too (World(scene, part)).
    if (opt.peers) opt.peers->gather(world);
    if (Status e = write_outputs(0, false)) return *e;
    if (earlier) {
      warn(fmt::format("{} held an earlier run; this run replaces it (use --resume to continue a run instead)",
                       dir.string()));
    }
    remove_earlier_outputs(outputs, dir, last);
    if (Status e = prune_marker(opt.out_dir, ours)) return *e;
    if (Status e = write_file_atomic((dir / "scene.resolved.json").string(), scene_to_json(scene))) return *e;
    if (Status e = write_file_atomic(stats_path, "")) return *e;
    if (Status e = write_stats(0)) return *e;
    world.release_parts();
  }
  gate.frame_zero_written();

  int signal = 0;
  StallWatch stall;
  const std::function<bool()> should_stop = [&] {
    if (stall.stalled(world.time(), world.last_dt())) return true;
    signal = opt.stop_requested ? opt.stop_requested() : 0;
    if (opt.peers) signal = opt.peers->stop_signal(signal);
    return signal != 0;
  };
  // Frame f's files; when stopped before it, a checkpoint of where the run
  // is, and when the disk is nearly full (`disk`), one of this moment if the
  // run keeps checkpoints to continue from.
  auto write_frame = [&](int f, bool stopped, const Status& disk) -> Status {
    if (stopped) return write_checkpoint(out, f - 1);
    if (disk) {
      if (scene.output.checkpoint_every > 0) (void)write_checkpoint(out, f - 1);
      return disk;
    }
    if (Status e = write_outputs(f, false)) return e;
    return write_stats(f);
  };
  gate.tell(std::nullopt, first, opt.resume ? &world : nullptr);
  for (int f = first; f <= last; ++f) {
    // Frame times from the frame number, not by adding 1/fps, so they are exact.
    const double t = f / static_cast<double>(scene.output.fps);
    if (Status e = world.advance_to(t, should_stop)) return *e;
    if (!stall.why.empty()) return stall_error(scene, world.time(), f, stall.why);
    const bool stopped = world.time() < t;
    const Status disk = stopped ? std::nullopt : check_disk(f);
    if (opt.peers) opt.peers->gather(world);
    const Status written = write_frame(f, stopped, disk);
    world.release_parts();
    if (opt.peers) opt.peers->frame_written(written);
    if (written) return *written;
    if (stopped) {
      summary.stopped_by = signal;
      summary.stopped_at = world.time();
      break;
    }
  }
  if (summary.stopped_by == 0) {
    for (const Output& o : outputs) {
      if (!o.enabled || !o.finish) continue;
      if (Status e = o.finish(warn)) return *e;
    }
  }
  summary.steps = world.step_count();
  summary.profile = world.profile();
  summary.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  return summary;
}

}  // namespace
}  // namespace wisp
