#pragma once
// The parts of the _wisp extension module, one file each (module.cpp joins
// them). Only the public headers (include/wisp/) are used.

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <string_view>

#include "wisp/compiled_scene.h"
#include "wisp/error.h"
#include "wisp/scene.h"

namespace wisp::python {

namespace py = pybind11;

// Raises the wisp.errors class of e's kind (wisp/errors.py). `origin` is
// the scene's path (or "<dict>") when e comes from reading a scene: then it
// is a wisp.SceneError, with the pointer, line and column taken from e.where.
[[noreturn]] void raise_error(const Error& e, std::string_view origin = {});

// A scene as Python holds it: the definitions, where they came from, and
// the colliders built from them, made when a World or a run first needs them.
struct SceneHandle {
  SceneDef def;
  std::string origin;  // the scene file's path, or "<dict>"
  std::shared_ptr<const CompiledScene> compiled;

  const std::shared_ptr<const CompiledScene>& compile();
};

// The SceneHandle behind a wisp.Scene (its _core) or a _wisp.Scene itself.
SceneHandle& scene_handle(const py::object& scene);

void bind_scene(py::module_& m);
void bind_particles(py::module_& m);
void bind_world(py::module_& m);
void bind_run(py::module_& m);

}  // namespace wisp::python
