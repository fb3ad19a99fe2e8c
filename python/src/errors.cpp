// wisp's Error as a Python exception. The classes are Python ones
// (wisp/errors.py), so that they can be caught, documented and subclassed
// like any other; this file only picks one and fills it in.
#include "bindings.h"

namespace wisp::python {
namespace {

const char* kind_name(Error::Kind k) {
  switch (k) {
    case Error::Kind::diverged: return "diverged";
    case Error::Kind::io: return "io";
    case Error::Kind::invalid_input: break;
  }
  return "invalid_input";
}

}  // namespace

void raise_error(const Error& e, std::string_view origin) {
  const py::object make = py::module_::import("wisp.errors").attr("_from_error");
  const py::object exc = make(kind_name(e.kind), e.where, e.message, std::string(origin));
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exc.ptr())), exc.ptr());
  throw py::error_already_set();
}

}  // namespace wisp::python
