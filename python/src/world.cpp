// _wisp.World: a simulation stepped from Python. Steps run without the GIL;
// advance_to() takes it back after each step only to let Python see a
// Ctrl-C, and stops there, so the world stays whole and can go on.
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <vector>

#include "bindings.h"
#include "particles.h"
#include "wisp/run.h"
#include "wisp/scene_load.h"
#include "wisp/world.h"

namespace wisp::python {
namespace {

struct PyWorld {
  std::unique_ptr<World> world;
  int threads = 0;                    // 0 = every core
  std::vector<std::string> warnings;  // every warning so far, oldest first

  void collect_warnings() {
    for (std::string& w : world->take_warnings()) warnings.push_back(std::move(w));
  }
};

int thread_count(const std::optional<int>& threads) {
  if (threads && *threads < 1) throw py::value_error("threads: expected at least 1 (or None for every core)");
  return threads.value_or(0);
}

std::unique_ptr<World> make_world(const std::shared_ptr<const CompiledScene>& compiled, int threads) {
  py::gil_scoped_release release;
  set_threads(threads);
  return std::make_unique<World>(compiled);
}

void step(PyWorld& w, double dt) {
  if (!std::isfinite(dt) || dt <= 0) throw py::value_error("dt: expected a time step > 0 s");
  Status s;
  {
    py::gil_scoped_release release;
    set_threads(w.threads);
    s = w.world->step(dt);
  }
  w.collect_warnings();
  if (s) raise_error(*s);
}

void advance_to(PyWorld& w, double t) {
  if (!std::isfinite(t)) throw py::value_error("t: expected a finite time in s");
  std::optional<py::error_already_set> interrupted;
  Status s;
  {
    py::gil_scoped_release release;
    set_threads(w.threads);
    s = w.world->advance_to(t, [&] {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() == 0) return false;
      interrupted.emplace();  // takes the pending exception (KeyboardInterrupt)
      return true;
    });
  }
  w.collect_warnings();
  if (s) raise_error(*s);
  if (interrupted) throw std::move(*interrupted);
}

// The same particles and emitters under another scene's parameters: the
// state carries over as a checkpoint would.
void set_scene(PyWorld& w, const py::object& scene) {
  const std::string state = w.world->save_state();
  std::unique_ptr<World> next = make_world(scene_handle(scene).compile(), w.threads);
  if (Status s = next->load_state(state)) {
    raise_error(Error{Error::Kind::invalid_input, "scene",
                      "cannot take this world's state: " + s->message +
                          " (only parameters that keep the emitters and the particle attributes can change)"});
  }
  w.collect_warnings();
  w.world = std::move(next);
}

py::dict profile_dict(const Profile& p) {
  py::dict d;
  for (std::size_t i = 0; i < stage_names.size(); ++i) d[py::str(std::string(stage_names[i]))] = p.seconds[i];
  return d;
}

}  // namespace

void bind_world(py::module_& m) {
  py::class_<PyWorld>(m, "World")
      // The analyzer loses the World's unique_ptr in pybind11's holder, which owns it.
      // NOLINTBEGIN(clang-analyzer-cplusplus.NewDeleteLeaks)
      .def(py::init([](const py::object& scene, std::optional<int> threads) {
             const int n = thread_count(threads);
             return PyWorld{make_world(scene_handle(scene).compile(), n), n, {}};
           }),
      // NOLINTEND(clang-analyzer-cplusplus.NewDeleteLeaks)
           py::arg("scene"), py::arg("threads") = py::none())
      .def("step", &step, py::arg("dt"))
      .def("advance_to", &advance_to, py::arg("t"))
      .def("stable_dt", [](const PyWorld& w) { return w.world->stable_dt(); })
      .def("set_scene", &set_scene, py::arg("scene"))
      .def("update", [](PyWorld& w) { w.world->update(); })
      .def_property_readonly("time", [](const PyWorld& w) { return w.world->time(); })
      .def_property_readonly("step_count", [](const PyWorld& w) { return w.world->step_count(); })
      .def_property_readonly("last_dt", [](const PyWorld& w) { return w.world->last_dt(); })
      .def_property_readonly("profile", [](const PyWorld& w) { return profile_dict(w.world->profile()); })
      .def("reset_profile", [](PyWorld& w) { w.world->reset_profile(); })
      .def_property_readonly("warnings", [](const PyWorld& w) { return w.warnings; })
      .def_property_readonly("mean_neighbours", [](const PyWorld& w) { return w.world->mean_neighbours(); })
      .def_property_readonly("memory_bytes", [](const PyWorld& w) { return w.world->memory_bytes(); })
      .def_property_readonly("scene_json", [](const PyWorld& w) { return scene_to_json(w.world->scene()); })
      .def_property_readonly("particles", [](const py::object& self) {
        return ParticleView{self, [](const py::object& o) -> const Particles& {
                              return o.cast<PyWorld&>().world->particles();
                            }};
      })
      .def("save_state", [](const PyWorld& w) { return py::bytes(w.world->save_state()); })
      .def("load_state", [](PyWorld& w, const py::bytes& b) {
        if (Status s = w.world->load_state(std::string(b))) raise_error(*s);
      }, py::arg("state"));
}

}  // namespace wisp::python
