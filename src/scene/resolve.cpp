// SceneDef -> JSON with every default written out (scene.resolved.json).
#include <cmath>

#include "scene/param_walk.h"
#include "wisp/scene_load.h"

namespace wisp {
namespace {

Json num(float v) { return float_json(v); }
Json vec(Vec3 v) { return vec3_json(v); }

Json quat(Quat q) { return {{"quaternion", Json::array({num(q.w), num(q.x), num(q.y), num(q.z)})}}; }

// An emitter's shape.
Json shape_json(const ShapeDef& s) {
  Json j;
  switch (s.type) {
    case ShapeType::point: j["type"] = "point"; j["center"] = vec(s.center); break;
    case ShapeType::sphere: j["type"] = "sphere"; j["center"] = vec(s.center); j["radius"] = num(s.radius); break;
    case ShapeType::disc:
      j["type"] = "disc"; j["center"] = vec(s.center); j["radius"] = num(s.radius); j["normal"] = vec(s.normal);
      break;
    default: j["type"] = "box"; j["center"] = vec(s.center); j["size"] = vec(s.size); break;
  }
  return j;
}

const char* collider_shape_name(ShapeType t) {
  switch (t) {
    case ShapeType::plane: return "plane";
    case ShapeType::box: return "box";
    case ShapeType::sphere: return "sphere";
    case ShapeType::cylinder: return "cylinder";
    case ShapeType::capsule: return "capsule";
    case ShapeType::cone: return "cone";
    case ShapeType::torus: return "torus";
    case ShapeType::mesh: return "mesh";
    case ShapeType::csg_union: return "union";
    case ShapeType::csg_intersection: return "intersection";
    case ShapeType::csg_difference: return "difference";
    case ShapeType::shell: return "shell";
    case ShapeType::point:
    case ShapeType::disc: break;
  }
  return "sphere";
}

Json collider_shape_json(const ShapeDef& s) {
  Json j;
  j["type"] = collider_shape_name(s.type);
  j[s.type == ShapeType::plane ? "point" : "center"] = vec(s.center);
  j["rotation"] = quat(s.rotation);
  j["scale"] = num(s.scale);
  switch (s.type) {
    case ShapeType::plane: j["normal"] = vec(s.normal); break;
    case ShapeType::box: j["size"] = vec(s.size); break;
    case ShapeType::sphere: j["radius"] = num(s.radius); break;
    case ShapeType::cylinder:
      j["radius"] = num(s.radius); j["height"] = num(s.height); j["capped"] = s.capped;
      if (!s.capped) j["thickness"] = num(s.thickness);
      break;
    case ShapeType::capsule: j["radius"] = num(s.radius); j["height"] = num(s.height); break;
    case ShapeType::cone: j["radius"] = num(s.radius); j["top_radius"] = num(s.top_radius); j["height"] = num(s.height); break;
    case ShapeType::torus: j["radius"] = num(s.radius); j["tube_radius"] = num(s.tube_radius); break;
    case ShapeType::mesh: j["file"] = s.file; j["voxel"] = num(s.voxel); j["thickness"] = num(s.thickness); break;
    case ShapeType::shell: j["thickness"] = num(s.thickness); j["open"] = s.open; break;
    default: break;
  }
  if (!s.children.empty()) {
    Json c = Json::array();
    for (const ShapeDef& k : s.children) c.push_back(collider_shape_json(k));
    j["children"] = c;
  }
  return j;
}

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
    else if (p.key == "shape") out[std::string(p.key)] = shape_json(e.shape);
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
  j["domain"] = section_json(params::domain_table(), s.domain);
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
