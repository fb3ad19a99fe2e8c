// world.particles and a frame's particles: the registry's attributes by name,
// each a NumPy array over the engine's memory (no copy), read-only because a
// write would bypass what the step keeps consistent (the grid's sort, the
// density of the neighbours).
#include "particles.h"

#include <pybind11/stl.h>

#include <vector>

namespace wisp::python {
namespace {

py::dtype dtype_of(AttrType t) {
  switch (t) {
    case AttrType::u32: return py::dtype::of<uint32_t>();
    case AttrType::u8: return py::dtype::of<uint8_t>();
    case AttrType::f32: break;
  }
  return py::dtype::of<float>();
}

const void* data_of(const Particles& p, AttrId a) {
  switch (p.attributes()[a].type) {
    case AttrType::u32: return p.u32(a).data();
    case AttrType::u8: return p.u8(a).data();
    case AttrType::f32: break;
  }
  return p.f32(a).data();
}

AttrId id_of(const ParticleView& v, const std::string& name) {
  const AttrId a = v.particles().find(name);
  if (a >= v.particles().attributes().size()) throw py::key_error(name);
  return a;
}

std::vector<std::string> names(const ParticleView& v) {
  std::vector<std::string> out;
  for (const AttrInfo& i : v.particles().attributes()) out.push_back(i.name);
  return out;
}

}  // namespace

py::array attribute_array(const ParticleView& v, const std::string& name) {
  const AttrId a = id_of(v, name);
  const AttrInfo& info = v.particles().attributes()[a];
  const auto n = static_cast<py::ssize_t>(v.particles().size());
  const auto stride = static_cast<py::ssize_t>(info.bytes());
  // An empty column may have no storage; NumPy then needs an array of its own.
  if (n == 0) return py::array(dtype_of(info.type), std::vector<py::ssize_t>{0});
  py::array arr(dtype_of(info.type), std::vector<py::ssize_t>{n}, std::vector<py::ssize_t>{stride},
                data_of(v.particles(), a), v.owner);
  arr.attr("setflags")(py::arg("write") = false);
  return arr;
}

void bind_particles(py::module_& m) {
  py::class_<ParticleView>(m, "Particles", R"doc(
Particle attributes by name: ``particles["temperature"]`` is a NumPy array
(float32, uint32 or uint8) that views the engine's memory without copying.
A World's arrays are valid until its next step (which may move, reorder or
resize them): take what you need, or copy(), before stepping again. They are
read-only. Keys are the registry's attribute names in order (x y z vx vy vz
density pressure temperature age composition id, then the scene's own).
)doc")
      .def("__getitem__", &attribute_array, py::arg("name"))
      .def("__contains__", [](const ParticleView& v, const std::string& name) {
        return v.particles().find(name) < v.particles().attributes().size();
      })
      .def("__len__", [](const ParticleView& v) { return v.particles().attributes().size(); })
      .def("__iter__", [](const ParticleView& v) { return py::iter(py::cast(names(v))); })
      .def("keys", &names, "The attribute names, in registry order.")
      .def_property_readonly("count", [](const ParticleView& v) { return v.particles().size(); },
                             "The number of particles.")
      .def_property_readonly("units", [](const ParticleView& v) {
        py::dict d;
        for (const AttrInfo& i : v.particles().attributes()) d[py::str(i.name)] = i.unit;
        return d;
      }, "Each attribute's unit (\"m\", \"m/s\", \"K\", \"kg/m^3\"; \"1\" for fractions; \"\" for ids).")
      .def_property_readonly("exported", [](const ParticleView& v) {
        std::vector<std::string> out;
        for (const AttrInfo& i : v.particles().attributes()) {
          if (i.exported) out.push_back(i.name);
        }
        return out;
      }, "The attributes frame files hold.")
      .def("copy", [](const ParticleView& v) {
        py::dict d;
        for (const std::string& n : names(v)) d[py::str(n)] = attribute_array(v, n).attr("copy")();
        return d;
      }, "Every attribute as an array of its own (a dict), valid after later steps.")
      .def("__repr__", [](const ParticleView& v) {
        return "<wisp.Particles: " + std::to_string(v.particles().size()) + " particles, " +
               std::to_string(v.particles().attributes().size()) + " attributes>";
      });
}

}  // namespace wisp::python
