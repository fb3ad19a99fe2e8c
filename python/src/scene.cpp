// _wisp.Scene: a validated scene, its resolved JSON and setting a value by
// its JSON pointer. wisp/scene.py builds the key access (scene["solver"],
// scene.solver.viscosity) on these few calls.
#include <pybind11/stl.h>

#include "bindings.h"
#include "wisp/scene_load.h"

namespace wisp::python {

const std::shared_ptr<const CompiledScene>& SceneHandle::compile() {
  if (!compiled) {
    auto c = compile_scene(def, origin);
    if (!c) raise_error(c.error(), origin);
    compiled = std::move(*c);
  }
  return compiled;
}

SceneHandle& scene_handle(const py::object& scene) {
  if (py::isinstance<SceneHandle>(scene)) return scene.cast<SceneHandle&>();
  if (py::hasattr(scene, "_core")) return scene.attr("_core").cast<SceneHandle&>();
  throw py::type_error("expected a wisp.Scene (wisp.Scene.load(path) or wisp.Scene.from_dict(d))");
}

namespace {

// Colliders are built as soon as the scene is read, as `wisp validate`
// builds them, so a mesh that cannot be read is an error here too.
SceneHandle compiled_handle(SceneDef def, std::string origin) {
  SceneHandle h{std::move(def), std::move(origin), nullptr};
  h.compile();
  return h;
}

SceneHandle load(const std::string& path) {
  auto def = load_scene_file(path);
  if (!def) raise_error(def.error(), path);
  return compiled_handle(std::move(*def), path);
}

SceneHandle parse(const std::string& text, const std::string& origin) {
  auto def = parse_scene(text, origin);
  if (!def) raise_error(def.error(), origin);
  return compiled_handle(std::move(*def), origin);
}

void set_value(SceneHandle& h, const std::string& pointer, const std::string& value_json) {
  auto next = with_scene_value(h.def, pointer, value_json, h.origin);
  if (!next) raise_error(next.error(), h.origin);
  SceneHandle updated = compiled_handle(std::move(*next), h.origin);
  h = std::move(updated);
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<SceneHandle>(m, "Scene", "A validated scene (the compiled part of wisp.Scene).")
      .def_static("load", &load, py::arg("path"), "Reads and validates a scene file.")
      .def_static("parse", &parse, py::arg("text"), py::arg("origin") = "<string>",
                  "Validates scene text; `origin` names it in errors.")
      .def("to_json", [](const SceneHandle& h) { return scene_to_json(h.def); },
           "The resolved scene, as scene.resolved.json holds it.")
      .def("set", &set_value, py::arg("pointer"), py::arg("value_json"),
           "Sets the value at a JSON pointer (value given as JSON text), validated as in a scene file.")
      .def("copy", [](const SceneHandle& h) { return SceneHandle(h); })
      .def_property_readonly("origin", [](const SceneHandle& h) { return h.origin; })
      .def_property_readonly("name", [](const SceneHandle& h) { return h.def.name; });
}

}  // namespace wisp::python
