#pragma once
// Particle attributes as NumPy arrays over the engine's own memory.

#include <pybind11/numpy.h>

#include "bindings.h"
#include "wisp/particles.h"

namespace wisp::python {

// A set of particles (a World's, or a frame read from a file) seen from
// Python. `owner` is the Python object that holds them; every array handed
// out keeps a reference to it. They are looked up through `get` at each use,
// since a World may replace its state (World.set_scene).
struct ParticleView {
  py::object owner;
  const Particles& (*get)(const py::object& owner) = nullptr;
  const Particles& particles() const { return get(owner); }
};

// The attribute `name` as a read-only array viewing the particles' memory.
py::array attribute_array(const ParticleView& v, const std::string& name);

}  // namespace wisp::python
