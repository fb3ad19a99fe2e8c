// SceneDef -> JSON with every default written out (scene.resolved.json).
#include <cmath>

#include "scene/face_names.h"
#include "scene/param_walk.h"
#include "wisp/scene_load.h"

namespace wisp {
namespace {

Json num(float v) { return float_json(v); }
Json vec(Vec3 v) { return vec3_json(v); }

Json quat(Quat q) { return {{"quaternion", Json::array({num(q.w), num(q.x), num(q.y), num(q.z)})}}; }

// A shape: its type, then its type's keys. A type the list lacks (a scene
// made in code) is written as the list's fallback.
Json shape_json(const ShapeDef& s, std::span<const params::ShapeKind> kinds, ShapeType fallback) {
  const params::ShapeKind* kind = params::find_shape(kinds, s.type);
  if (!kind) kind = params::find_shape(kinds, fallback);
  Json j;
  j["type"] = kind->name;
  write_params(j, *kind->keys, &s, [&](const params::Param& p, Json& out) {
    if (p.key == "rotation") out[std::string(p.key)] = quat(s.rotation);
    else if (p.key == "children") {
      if (s.children.empty()) return true;
      Json c = Json::array();
      for (const ShapeDef& k : s.children) c.push_back(shape_json(k, kinds, fallback));
      out[std::string(p.key)] = c;
    } else if (is<&ShapeDef::thickness>(p) && s.type == ShapeType::cylinder) {
      return s.capped;  // an open tube's wall only
    } else {
      return false;
    }
    return true;
  });
  return j;
}

Json emitter_shape_json(const ShapeDef& s) { return shape_json(s, params::emitter_shapes(), ShapeType::box); }
Json collider_shape_json(const ShapeDef& s) { return shape_json(s, params::collider_shapes(), ShapeType::sphere); }

Json motion_json(const MotionDef& m) {
  Json j = Json::object();
  write_params(j, params::motion_table(), &m, [&](const params::Param& p, Json& out) {
    if (is<&MotionDef::pivot>(p)) {
      if (m.pivot_set) write_param(out, p, &m);
      return true;
    }
    if (p.key != "keyframes") return false;
    if (!m.keyframes.empty()) {
      Json k = Json::array();
      for (const Keyframe& f : m.keyframes) {
        k.push_back({{"time", f.time}, {"position", vec(f.position)}, {"rotation", quat(f.rotation)}});
      }
      out[std::string(p.key)] = k;
    }
    return true;
  });
  return j;
}

Json collider_json(const ColliderDef& c) {
  Json j = Json::object();
  write_params(j, params::collider_table(), &c, [&](const params::Param& p, Json& out) {
    if (p.key == "shape") out[std::string(p.key)] = collider_shape_json(c.shape);
    else if (p.key == "material" && !c.material.name.empty()) out[std::string(p.key)] = c.material.name;  // empty in a scene made in code
    else if (p.sub == &params::motion_table()) out[std::string(p.key)] = motion_json(c.motion);
    else return false;
    return true;
  });
  return j;
}

Json composition_json(const CompositionDef& c) {
  Json j = Json::object();
  write_params(j, params::composition_table(), &c, [&](const params::Param& p, Json& out) {
    if (p.key == "species") {
      // The gas as the scene gave it: a molar mass, or species fractions.
      if (c.molar_mass > 0) {
        write_param(out, row<&CompositionDef::molar_mass>(params::composition_table()), &c);
      } else {
        Json sp = Json::object();
        for (const auto& f : c.species) sp[f.species] = num(f.mass_fraction);
        out[std::string(p.key)] = sp;
      }
      return true;
    }
    return p.has(params::kCustom);  // the preset is not written; the molar mass is, above
  });
  return j;
}

Json render_json(const RenderDef& r) {
  Json j = Json::object();
  write_params(j, params::render_table(), &r, [&](const params::Param& p, Json& out) {
    if (p.key == "size") {
      out[std::string(p.key)] = {r.width, r.height};
      return true;
    }
    // An unset camera stays unset: it frames whatever domain the scene has.
    return p.sub == &params::camera_table() && !r.camera.set;
  });
  return j;
}

Json emitter_json(const EmitterDef& e, const std::vector<CompositionDef>& compositions) {
  Json j = Json::object();
  write_params(j, params::emitter_table(), &e, [&](const params::Param& p, Json& out) {
    if (p.key == "composition") out[std::string(p.key)] = compositions[static_cast<std::size_t>(e.composition)].name;
    else if (p.key == "shape") out[std::string(p.key)] = emitter_shape_json(e.shape);
    else if (is<&EmitterDef::stop>(p)) out[std::string(p.key)] = std::isinf(e.stop) ? Json(nullptr) : Json(e.stop);
    else return false;
    return true;
  });
  return j;
}

Json solver_json(const SolverDef& v) {
  Json j = Json::object();
  write_params(j, params::solver_table(), &v, [&](const params::Param& p, Json& out) {
    if (p.sub != &params::time_step_table()) return false;
    const params::Table& rows = *p.sub;
    Json ts = Json::object();
    if (v.time_step.adaptive) {
      write_param(ts, row<&TimeStepDef::max>(rows), &v.time_step);
      write_param(ts, row<&TimeStepDef::cfl>(rows), &v.time_step);
    } else {
      write_param(ts, row<&TimeStepDef::fixed>(rows), &v.time_step);
    }
    out[std::string(p.key)] = ts;
    return true;
  });
  return j;
}

Json output_json(const OutputDef& o) {
  Json j = Json::object();
  write_params(j, params::output_table(), &o, [&](const params::Param& p, Json& out) {
    if (p.key == "preview_size") out[std::string(p.key)] = {o.preview_width, o.preview_height};
    else if (p.sub == &params::render_table()) out[std::string(p.key)] = render_json(o.render);
    else return false;
    return true;
  });
  return j;
}

Json domain_json(const DomainDef& d) {
  Json j = Json::object();
  write_params(j, params::domain_table(), &d, [&](const params::Param& p, Json& out) {
    if (p.key != "faces") return false;
    Json faces = Json::object();
    for (int f = 0; f < kFaceCount; ++f) {
      const FaceType type = d.face_type(f);
      if (type == FaceType::inflow) {
        faces[std::string(kFaceNames[f])] = {{"type", "inflow"}, {"velocity", vec(d.faces[static_cast<std::size_t>(f)].velocity)}};
      } else {
        faces[std::string(kFaceNames[f])] = type == FaceType::wall ? "wall" : "outflow";
      }
    }
    out[std::string(p.key)] = faces;
    return true;
  });
  return j;
}

template <class S>
Json section_json(const params::Table& t, const S& owner) {
  Json j = Json::object();
  write_params(j, t, &owner);
  return j;
}

}  // namespace

std::string scene_to_json(const SceneDef& s) {
  Json j;
  j["name"] = s.name;
  j["domain"] = domain_json(s.domain);
  j["ambient"] = section_json(params::ambient_table(), s.ambient);
  j["solver"] = solver_json(s.solver);
  Json comps = Json::object();
  for (const auto& c : s.compositions) comps[c.name] = composition_json(c);
  j["compositions"] = comps;
  Json ems = Json::array();
  for (const auto& e : s.emitters) ems.push_back(emitter_json(e, s.compositions));
  j["emitters"] = ems;
  Json cols = Json::array();
  for (const auto& c : s.colliders) cols.push_back(collider_json(c));
  j["colliders"] = cols;
  j["output"] = output_json(s.output);
  return j.dump(2) + "\n";
}

}  // namespace wisp
