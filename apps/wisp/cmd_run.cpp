// wisp run SCENE [--out DIR | --resume DIR] [--frames N] [--checkpoint-every N] [--threads T] [--quiet] [--force]
#include <signal.h>
#include <unistd.h>

#include <csignal>

#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "progress.h"
#include "wisp/estimate.h"
#include "wisp/io.h"
#include "wisp/run.h"
#include "wisp/scene_load.h"
#include "wisp/threads.h"
#ifdef WISP_HAS_MPI
#include "wisp/spread.h"
#endif

namespace wisp::cli {
namespace {

// SIGINT, SIGTERM or SIGHUP (the terminal went away) asks the run to stop
// after its current step, with a checkpoint; a second SIGINT stops at once. Every file wisp writes is
// renamed into place whole, so even then none is left half-written.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) {
  if (sig == SIGINT && g_stop_signal == SIGINT) {
    remove_unfinished_file();  // the files already renamed into place are whole
    ::_exit(128 + SIGINT);
  }
  g_stop_signal = sig;
}

void catch_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGHUP: return "SIGHUP";
    default: return "SIGTERM";
  }
}

struct RunArgs {
  std::string scene;
  std::string out;
  int frames = -1;
  int checkpoint_every = -1;
  int threads = 0;
  bool quiet = false;
  bool force = false;
  bool out_given = false;  // --out was on the command line, even as ""
  std::string resume;
};

int run(const RunArgs& a) {
  // An empty --out is a slip (an unset shell variable), not a wish for the default folder.
  if (a.out_given && a.out.empty()) {
    return report(Error{Error::Kind::invalid_input, "--out",
                        "is empty; give a folder, or leave --out out to write to out/<scene name>"});
  }
  const bool first = process_rank() == 0;
  auto compiled = load_compiled_scene(a.scene);
#ifdef WISP_HAS_MPI
  const MpiSession& session = *mpi_session();
  // Each step that one process alone could fail is agreed on, so that none
  // waits for one that stopped.
  auto agreed = [&session](const Status& s) -> Status {
    if (session.all(!s)) return std::nullopt;
    return s ? s : Status(Error{Error::Kind::invalid_input, "mpirun", "another process of the run stopped here"});
  };
  if (Status e = agreed(compiled ? Status() : Status(compiled.error()))) return report(*e);
#else
  auto agreed = [](const Status& s) { return s; };
  if (!compiled) return report(compiled.error());
#endif
  if (a.frames >= 0 || a.checkpoint_every >= 0) {
    OutputDef output = (*compiled)->def().output;
    if (a.frames >= 0) output.frames = a.frames;
    if (a.checkpoint_every >= 0) output.checkpoint_every = a.checkpoint_every;
    *compiled = (*compiled)->with_output(output);
  }
  const SceneDef* scene = &(*compiled)->def();
  if (process_count() > 1) {
    // Every process refuses alike, before anything is written.
    if (Status e = refuse_spread(*scene)) {
      e->where = a.scene + ": " + e->where;
      return report(*e);
    }
  }
  for (const auto& w : estimate(*scene).warnings) {
    if (first) std::fprintf(stderr, "wisp: warning: %s: %s\n", a.scene.c_str(), w.c_str());
  }
  RunOptions opt;
  opt.out_dir = a.out.empty() ? "out/" + slug(scene->name) : a.out;
  if (!a.resume.empty()) {
    if (!a.out.empty() && a.out != a.resume) {
      return report(Error{Error::Kind::invalid_input, "--resume",
                          "continues the run in its own folder; give --resume DIR without a different --out"});
    }
    opt.out_dir = a.resume;
    opt.resume = true;
  }
  // Refused before anything is written, unless the user knows better.
  if (!a.force && !opt.resume) {
    const Status refused = first ? check_resources(a.scene, *scene, estimate(*scene), opt.out_dir) : Status();
    if (Status e = agreed(refused)) return report(*e);
  }
  opt.threads = a.threads;
  opt.force = a.force;
  if (Status e = agreed(start_threads(a.threads))) return report(*e);
  ProgressReporter progress(a.quiet || !first, ::isatty(STDERR_FILENO) != 0);
  catch_stop_signals();
  opt.stop_requested = [] { return static_cast<int>(g_stop_signal); };
  opt.on_frame = [&](const RunProgress& p) { progress.update(p); };
  opt.on_warning = [&](const std::string& w) {
    progress.finish();  // ends a progress bar's line first
    std::fprintf(stderr, "wisp: warning: %s: %s\n", a.scene.c_str(), w.c_str());
  };
#ifdef WISP_HAS_MPI
  auto result = run_scene_spread(*compiled, opt, session);
#else
  auto result = run_scene(*compiled, opt);
#endif
  progress.finish();
  if (!result) {
    const int code = report(result.error());
    if (result.error().kind == Error::Kind::diverged && first) {
      std::fprintf(stderr, "wisp: the frames written before it in %s/frames are complete\n", opt.out_dir.c_str());
    }
    return code;
  }
  if (!first) return result->stopped_by != 0 ? 128 + result->stopped_by : exit_ok;
  if (result->stopped_by != 0) {
    std::fprintf(stderr,
                 "wisp: stopped by %s at t = %.4f s, with a checkpoint in %s/checkpoints; continue with:\n"
                 "  wisp run %s --resume %s\n",
                 signal_name(result->stopped_by), result->stopped_at, opt.out_dir.c_str(),
                 a.scene.c_str(), opt.out_dir.c_str());
    return 128 + result->stopped_by;
  }
  if (result->resumed_from >= 0 && result->resumed_from >= scene->output.frames) {
    std::printf("wisp: %s is already complete: its newest checkpoint is of its last frame, %d; nothing was run\n",
                opt.out_dir.c_str(), result->resumed_from);
    return exit_ok;
  }
  if (result->resumed_from >= 0) {
    std::printf("wisp: resumed from the checkpoint of frame %d\n", result->resumed_from);
  }
  const int frames = result->frames_written;
  std::printf(
      "wisp: %s: %d frames, %llu steps in %.1f s\n"
      "  particle frames: %s/frames/frame_NNNNN.ply (binary PLY: ParaView, Blender, MeshLab)\n"
      "  previews:        %s/previews/*.png\n"
      "  stats:           %s/stats.jsonl (one JSON object per frame)\n"
      "  resolved scene:  %s/scene.resolved.json\n",
      scene->name.c_str(), frames, static_cast<unsigned long long>(result->steps), result->wall_seconds,
      opt.out_dir.c_str(), opt.out_dir.c_str(), opt.out_dir.c_str(), opt.out_dir.c_str());
  // The outputs the scene asks for beside those every run writes.
  const OutputDef& o = scene->output;
  const char* dir = opt.out_dir.c_str();
  if (o.render.enabled) std::printf("  renders:         %s/render/*.png\n", dir);
  if (o.exports.vdb) std::printf("  volumes:         %s/vdb/*.vdb (OpenVDB: Blender, Houdini)\n", dir);
  if (o.exports.vtk) std::printf("  VTK particles:   %s/vtk/frames.pvd (ParaView)\n", dir);
  if (o.checkpoint_every > 0) std::printf("  checkpoints:     %s/checkpoints/ (wisp run ... --resume)\n", dir);
  return exit_ok;
}

}  // namespace

void add_run(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scene and write its frames, previews and stats");
  cmd->add_option("scene", args->scene, "Scene file (JSON)")->required();
  cmd->add_option("--out", args->out, "Output folder (default: out/<scene name>)");
  cmd->add_option("--frames", args->frames, "Number of frames after frame 0 (overrides output.frames)")
      ->check(CLI::Range(0, 10000000));  // the bounds of output.frames
  // Not CLI::PositiveNumber: its message reads "Value 0 not in range 0.000000 to 1.79e308".
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "Write a checkpoint every N frames (overrides output.checkpoint_every; 0 = none)")
      ->check(CLI::Range(0, 10000000));
  cmd->add_option("--threads", args->threads, "Threads to use (default: every core)")->check(CLI::Range(1, 4096));
  cmd->add_flag("--quiet", args->quiet, "No progress output");
  cmd->add_option("--resume", args->resume, "Continue the run in DIR from its last good checkpoint")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--force", args->force,
                "Override the refusals that guard a run: a scene estimated to need more time steps, memory or disk "
                "than it can have, a folder that holds files wisp did not write (they are left alone), a resume past "
                "missing or damaged frames or stats");
  cmd->callback([args, cmd, &exit_code] {
    args->out_given = cmd->count("--out") > 0;
    exit_code = run(*args);
  });
}

}  // namespace wisp::cli
