// _wisp.run (the CLI's `wisp run`, its errors as exceptions) and reading a
// run's folder back (wisp/read_run.py builds on open_run and read_frame).
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <csignal>
#include <optional>

#include "bindings.h"
#include "particles.h"
#include "wisp/estimate.h"
#include "wisp/frames.h"
#include "wisp/run.h"

namespace wisp::python {
namespace {

// What the run's callbacks (progress, warnings, Ctrl-C) raised: the run
// stops at the next step, as for a signal, and the exception is raised once
// it has returned.
struct PendingException {
  std::optional<py::error_already_set> error;

  // Runs f with the GIL; an exception it raises is kept.
  template <class F>
  void call(F&& f) {
    py::gil_scoped_acquire acquire;
    if (error) return;
    try {
      f();
    } catch (py::error_already_set& e) {
      error.emplace(std::move(e));
    }
  }
};

py::dict progress_dict(const RunProgress& p) {
  py::dict d;
  d["frame"] = p.frame;
  d["frames"] = p.frames;
  d["time"] = p.time;
  d["end_time"] = p.end_time;
  d["particles"] = p.particles;
  d["steps"] = p.steps;
  d["wall_seconds"] = p.wall_seconds;
  return d;
}

py::dict summary_dict(const RunSummary& s, const std::string& out) {
  py::dict d;
  d["out"] = out;
  d["frames_written"] = s.frames_written;
  d["resumed_from"] = s.resumed_from >= 0 ? py::cast(s.resumed_from) : py::none();
  d["steps"] = s.steps;
  d["wall_seconds"] = s.wall_seconds;
  py::dict profile;
  for (std::size_t i = 0; i < stage_names.size(); ++i) {
    profile[py::str(std::string(stage_names[i]))] = s.profile.seconds[i];
  }
  d["profile"] = profile;
  d["warnings"] = s.warnings;
  return d;
}

void warn(const std::string& text) {
  const py::object category = py::module_::import("wisp.errors").attr("SimulationWarning");
  py::module_::import("warnings").attr("warn")(text, category, 2);
}

py::dict run(const py::object& scene, const std::string& out, std::optional<int> frames,
             std::optional<int> checkpoint_every, std::optional<int> threads, const py::object& progress,
             bool resume, bool force) {
  SceneHandle& h = scene_handle(scene);
  if (out.empty()) throw py::value_error("out: expected a folder");
  if (frames && *frames < 0) throw py::value_error("frames: expected 0 or more");
  if (checkpoint_every && *checkpoint_every < 0) throw py::value_error("checkpoint_every: expected 0 or more");
  if (threads && *threads < 1) throw py::value_error("threads: expected at least 1 (or None for every core)");
  std::shared_ptr<const CompiledScene> compiled = h.compile();
  if (frames || checkpoint_every) {
    OutputDef output = compiled->def().output;
    if (frames) output.frames = *frames;
    if (checkpoint_every) output.checkpoint_every = *checkpoint_every;
    compiled = compiled->with_output(output);
  }
  const SceneEstimate cost = estimate(compiled->def());
  for (const std::string& w : cost.warnings) warn(h.origin + ": " + w);
  // Refused before anything is written, as `wisp run` refuses it, unless forced.
  if (!force && !resume) {
    if (Status s = check_resources(h.origin, compiled->def(), cost, out)) raise_error(*s);
  }

  PendingException pending;
  RunOptions opt;
  opt.out_dir = out;
  opt.threads = threads.value_or(0);
  opt.resume = resume;
  opt.force = force;
  if (!progress.is_none()) {
    opt.on_frame = [&](const RunProgress& p) { pending.call([&] { progress(progress_dict(p)); }); };
  }
  opt.on_warning = [&](const std::string& w) { pending.call([&] { warn(h.origin + ": " + w); }); };
  opt.stop_requested = [&]() -> int {
    pending.call([] {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    });
    py::gil_scoped_acquire acquire;
    return pending.error ? SIGINT : 0;
  };
  Expected<RunSummary> result = [&] {
    py::gil_scoped_release release;
    return run_scene(compiled, opt);
  }();
  if (!result) raise_error(result.error());
  if (pending.error) {
    if (result->stopped_by != 0) {
      const py::object value = pending.error->value();
      if (py::hasattr(value, "add_note")) {
        value.attr("add_note")(py::str("wisp: the run stopped at t = {:.4f} s, with a checkpoint in {}/checkpoints; "
                                       "continue it with wisp.run(scene, \"{}\", resume=True)")
                                   .format(result->stopped_at, out, out));
      }
    }
    throw std::move(*pending.error);
  }
  return summary_dict(*result, out);
}

// A frame read from a file, kept by the arrays that view it.
struct FrameParticles {
  Particles particles;
};

ParticleView read_frame(const std::string& path) {
  auto p = wisp::read_frame(path);
  if (!p) raise_error(p.error());
  py::object owner = py::cast(FrameParticles{std::move(*p)});
  return ParticleView{owner, [](const py::object& o) -> const Particles& {
                        return o.cast<FrameParticles&>().particles;
                      }};
}

py::dict open_run(const std::string& dir) {
  auto r = wisp::open_run(dir);
  if (!r) raise_error(r.error());
  const std::string origin = r->dir + "/scene.resolved.json";
  py::dict d;
  d["dir"] = r->dir;
  d["scene"] = SceneHandle{r->scene, origin, r->compiled};
  d["frames"] = r->frames;
  std::vector<std::string> paths;
  std::vector<double> times;
  for (int f : r->frames) {
    paths.push_back(r->frame_path(f));
    times.push_back(r->frame_time(f));
  }
  d["paths"] = paths;
  d["times"] = times;
  return d;
}

}  // namespace

void bind_run(py::module_& m) {
  const py::class_<FrameParticles> frame_particles(m, "_FrameParticles");  // registered: read_frame returns it
  m.def("run", &run, py::arg("scene"), py::arg("out"), py::arg("frames") = py::none(),
        py::arg("checkpoint_every") = py::none(), py::arg("threads") = py::none(),
        py::arg("progress") = py::none(), py::arg("resume") = false, py::arg("force") = false);
  m.def("read_frame", &read_frame, py::arg("path"));
  m.def("open_run", &open_run, py::arg("dir"));
}

}  // namespace wisp::python
