// _wisp: the compiled part of the wisp package (python/wisp/__init__.py
// re-exports it with the pure-Python parts).
#include "bindings.h"

PYBIND11_MODULE(_wisp, m) {
  m.doc() = "The compiled part of the wisp package; use `import wisp`.";
  m.attr("version") = WISP_VERSION;
  wisp::python::bind_scene(m);
  wisp::python::bind_particles(m);
  wisp::python::bind_world(m);
  wisp::python::bind_run(m);
}
