#include "scene/load_air.h"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "scene/face_names.h"
#include "scene/json_reader.h"

namespace wisp {
namespace {

const Json* member(const Json& j, std::string_view key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(std::string(key));
  return it == j.end() ? nullptr : &*it;
}

bool given(const Json& scene, std::string_view section, std::string_view key) {
  const Json* s = member(scene, section);
  return s && member(*s, key);
}

// A key air mode does not take: refused where it is, with the reason.
void refuse(const std::string& pointer, std::string_view why) {
  throw SceneError{pointer, fmt::format("not used in air mode (ambient.air): {}; remove the key", why)};
}

// A band of air round the smoke takes the air beyond it to be still: refused
// where something else moves the air.
void refuse_band_where_air_moves(const SceneDef& s, bool inflow) {
  const float support = s.solver.support();
  if (s.ambient.air_band < support) {
    throw SceneError{"/ambient/air_band",
                     fmt::format("{} m is less than the kernel's support ({:.4g} m): the band's air would not give "
                                 "the smoke a whole neighbourhood; give at least that, or 0 to fill the domain",
                                 s.ambient.air_band, support)};
  }
  if (inflow) {
    throw SceneError{"/ambient/air_band", "wind from an inflow face moves all the domain's air, not only the band "
                                          "round the smoke; remove the key to fill the domain"};
  }
  for (std::size_t c = 0; c < s.colliders.size(); ++c) {
    if (!s.colliders[c].motion.moves()) continue;
    throw SceneError{"/ambient/air_band", fmt::format("collider /colliders/{} moves, and stirs air where there is "
                                                      "no smoke, which a band round the smoke leaves out; remove "
                                                      "the key to fill the domain", c)};
  }
}

}  // namespace

CompositionDef ambient_air_composition(const AmbientDef& ambient, const SolverDef& solver) {
  CompositionDef c;
  c.name = kAirComposition;
  c.species = {{"air", 1.0f}};
  c.temperature = ambient.temperature;
  c.cooling_rate = solver.cooling_rate;
  c.aerosol.loading = 0;
  c.color = {1, 1, 1};
  return c;
}

void resolve_air_mode(const Json& scene, SceneDef& s) {
  DomainDef& d = s.domain;
  bool open = false;
  for (int f = 0; f < kFaceCount; ++f) open = open || d.face_type(f) == FaceType::outflow;
  int inflow_axis = -1;
  for (int f = 0; f < kFaceCount; ++f) {
    if (d.face_type(f) != FaceType::inflow) continue;
    const std::string ptr = fmt::format("/domain/faces/{}", kFaceNames[f]);
    if (inflow_axis >= 0 && inflow_axis != face_axis(f)) {
      // Their buffers meet beyond the edge between them, where air would
      // enter from both at two velocities (sim/open_faces.h).
      throw SceneError{ptr, fmt::format("inflow faces on two axes ({} and {}) would both feed the edge between "
                                        "them; blow the wind in through the faces of one axis",
                                        "xyz"[inflow_axis], "xyz"[face_axis(f)])};
    }
    inflow_axis = face_axis(f);
    if (!s.ambient.air) {
      throw SceneError{ptr, "an inflow face blows in air, which only air mode simulates; set ambient.air to true, or "
                            "make the face \"wall\" or \"outflow\""};
    }
    const Vec3 v = d.faces[static_cast<std::size_t>(f)].velocity;
    const float inward = face_is_max(f) ? -v[face_axis(f)] : v[face_axis(f)];
    if (!(inward > 0)) {
      throw SceneError{ptr + "/velocity", fmt::format("the inflow's velocity must point into the domain (its {} "
                                                      "component {} 0)", "xyz"[face_axis(f)], face_is_max(f) ? "<" : ">")};
    }
    if (!open) {
      throw SceneError{ptr, "air blown into a domain with no outflow face has nowhere to go (the air is "
                            "incompressible); make another face \"outflow\""};
    }
  }
  if (s.ambient.air_band > 0 && !s.ambient.air) {
    throw SceneError{"/ambient/air_band", "a band of air round the smoke is simulated only in air mode; set "
                                          "ambient.air to true, or remove the key"};
  }
  if (!s.ambient.air) return;
  if (s.ambient.air_band > 0) refuse_band_where_air_moves(s, inflow_axis >= 0);

  // Each refused where it is given with a value that would do something; its
  // neutral value (what scene.resolved.json writes) is accepted.
  const bool still = s.ambient.wind.x == 0 && s.ambient.wind.y == 0 && s.ambient.wind.z == 0;
  if (given(scene, "ambient", "wind") && !still) {
    refuse("/ambient/wind", "the air's own particles move, and wind enters through an inflow face (domain.faces)");
  }
  if (given(scene, "solver", "drag") && s.solver.drag != 0) {
    refuse("/solver/drag", "the smoke's resistance comes from the air's particles it pushes aside");
  }
  if (given(scene, "solver", "buoyancy_scale") && s.solver.buoyancy_scale != 1) {
    refuse("/solver/buoyancy_scale", "buoyancy comes from gravity on every particle and the air's pressure");
  }
  // A preset's own entrainment is dropped; one the scene writes is refused.
  if (const Json* comps = member(scene, "compositions"); comps && comps->is_object()) {
    for (auto it = comps->begin(); it != comps->end(); ++it) {
      const Json* e = member(it.value(), "entrainment");
      if (e && !(e->is_number() && e->get<double>() == 0)) {
        refuse(pointer_join("/compositions", it.key()) + "/entrainment",
               "the smoke mixes with the air's particles around it (solver.mixing_diffusivity)");
      }
    }
  }
  s.solver.drag = 0;
  for (CompositionDef& c : s.compositions) c.entrainment = 0;
  if (!given(scene, "solver", "pressure_solver")) s.solver.pressure_solver = PressureSolver::dfsph;
  // The buoyant contrasts the air's pressure must carry are small (1 % for
  // warm air): in a closed domain a light parcel's start, which the added
  // mass sets, came out 30 % slow at the 0.1 % smoke-only bound and within 2 %
  // of theory at 0.01 %. With open faces the two-signed solve
  // (sim/pressure_solve.cpp) gave it within 1 % at 0.1 %; the band's edge is open too.
  bool any_open = s.ambient.air_band > 0;
  for (int f = 0; f < kFaceCount; ++f) any_open = any_open || !d.is_wall(f);
  const Json* solver = member(scene, "solver");
  const Json* dfsph = solver ? member(*solver, "dfsph") : nullptr;
  if (!dfsph || !member(*dfsph, "max_density_error")) s.solver.dfsph.max_density_error = any_open ? 1e-3f : 1e-4f;

  // A container's outside is solid: the air it holds is a closed volume
  // whatever the domain's faces do.
  for (std::size_t c = 0; c < s.colliders.size(); ++c) {
    if (s.colliders[c].role != ColliderRole::container) continue;
    for (std::size_t k = 0; k < s.emitters.size(); ++k) {
      const EmitterDef& e = s.emitters[k];
      if (e.mode != EmitMode::continuous || e.rate <= 0) continue;
      throw SceneError{fmt::format("/emitters/{}", k),
                       fmt::format("a continuous emitter adds gas, and container /colliders/{} holds a closed volume "
                                   "of incompressible air with no room for it; make the vessel an obstacle whose "
                                   "shape is a \"shell\" open where the gas leaves, or make the emitter a burst",
                                   c)};
    }
  }
  if (open) return;
  for (std::size_t k = 0; k < s.emitters.size(); ++k) {
    const EmitterDef& e = s.emitters[k];
    if (e.mode != EmitMode::continuous || e.rate <= 0) continue;
    throw SceneError{fmt::format("/emitters/{}", k),
                     "a continuous emitter adds gas, and a closed domain of incompressible air has no room for it; "
                     "make a face of the domain \"outflow\" (domain.faces), or make the emitter a burst"};
  }
}

}  // namespace wisp
