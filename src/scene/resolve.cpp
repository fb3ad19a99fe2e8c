// SceneDef -> JSON with every default written out (scene.resolved.json).
#include <cmath>

#include "scene/json_reader.h"
#include "wisp/scene_load.h"

namespace wisp {
namespace {

// Floats printed as the shortest decimal that reads back to the same float.
Json num(float v) {
  char buf[32];
  for (int prec = 6; prec <= 9; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return Json::parse(buf);
}
Json vec(Vec3 v) { return Json::array({num(v.x), num(v.y), num(v.z)}); }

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
  Json j{{"velocity", vec(m.velocity)}, {"angular_velocity", vec(m.angular_velocity)}};
  if (m.pivot_set) j["pivot"] = vec(m.pivot);
  if (!m.keyframes.empty()) {
    Json k = Json::array();
    for (const Keyframe& f : m.keyframes) {
      k.push_back({{"time", f.time}, {"position", vec(f.position)}, {"rotation", quat(f.rotation)}});
    }
    j["keyframes"] = k;
  }
  j["interpolation"] = m.interpolation == Interpolation::smooth ? "smooth" : "linear";
  return j;
}

Json collider_json(const ColliderDef& c) {
  const MaterialDef& m = c.material;
  Json j{{"shape", collider_shape_json(c.shape)},
         {"role", c.role == ColliderRole::container ? "container" : "obstacle"}};
  if (!m.name.empty()) j["material"] = m.name;  // empty in a scene made in code
  j["friction"] = num(m.friction);
  j["roughness"] = num(m.roughness);
  j["restitution"] = num(m.restitution);
  j["temperature"] = num(m.temperature);
  j["heat_transfer"] = num(m.heat_transfer);
  j["deposition"] = num(m.deposition);
  j["porosity"] = num(m.porosity);
  j["pressure_loss"] = num(m.pressure_loss);
  j["filtering"] = num(m.filtering);
  j["motion"] = motion_json(c.motion);
  return j;
}

Json composition_json(const CompositionDef& c) {
  Json j;
  if (c.molar_mass > 0) {
    j["molar_mass"] = num(c.molar_mass);
  } else {
    Json sp = Json::object();
    for (const auto& f : c.species) sp[f.species] = num(f.mass_fraction);
    j["species"] = sp;
  }
  j["temperature"] = num(c.temperature);
  j["cooling_rate"] = num(c.cooling_rate);
  j["thermal_diffusivity"] = num(c.thermal_diffusivity);
  j["entrainment"] = num(c.entrainment);
  j["aerosol"] = {{"loading", num(c.aerosol.loading)},
                  {"diameter", num(c.aerosol.diameter)},
                  {"density", num(c.aerosol.density)},
                  {"evaporation_rate", num(c.aerosol.evaporation_rate)},
                  {"evaporates_to", c.aerosol.evaporates_to}};
  j["color"] = vec(c.color);
  j["albedo"] = num(c.albedo);
  j["extinction"] = num(c.extinction);
  j["lifetime"] = num(c.lifetime);
  j["fade_in"] = num(c.fade_in);
  j["fade_out"] = num(c.fade_out);
  return j;
}

Json render_json(const RenderDef& r) {
  Json j = {{"enabled", r.enabled}, {"every", r.every}, {"size", {r.width, r.height}}};
  // An unset camera stays unset: it frames whatever domain the scene has.
  if (r.camera.set) {
    j["camera"] = {{"position", vec(r.camera.position)}, {"target", vec(r.camera.target)}, {"fov", num(r.camera.fov)}};
  }
  j["light"] = {{"type", r.light == LightType::point ? "point" : "directional"},
                {"direction", vec(r.light_direction)},
                {"position", vec(r.light_position)},
                {"color", vec(r.light_color)},
                {"intensity", num(r.light_intensity)}};
  j["sky"] = {{"color", vec(r.sky_color)}, {"intensity", num(r.sky_intensity)}};
  j["background"] = vec(r.background);
  j["ground"] = r.ground;
  j["ground_color"] = vec(r.ground_color);
  j["voxel"] = num(r.voxel);
  j["step"] = num(r.step);
  j["shadows"] = r.shadows;
  j["video"] = r.video;
  return j;
}

Json export_json(const ExportDef& e) {
  return {{"vdb", e.vdb},
          {"vtk", e.vtk},
          {"vtk_format", e.vtk_kind == VtkKind::unstructured ? "vtu" : "vtp"},
          {"every", e.every},
          {"voxel", num(e.voxel)}};
}

}  // namespace

std::string scene_to_json(const SceneDef& s) {
  Json j;
  j["name"] = s.name;
  j["domain"] = {{"min", vec(s.domain.min)},
                 {"max", vec(s.domain.max)},
                 {"boundary", s.domain.boundary == Boundary::closed ? "closed" : "open"},
                 {"friction", num(s.domain.friction)},
                 {"restitution", num(s.domain.restitution)}};
  j["ambient"] = {{"temperature", num(s.ambient.temperature)},
                  {"pressure", num(s.ambient.pressure)},
                  {"gravity", vec(s.ambient.gravity)},
                  {"wind", vec(s.ambient.wind)}};
  const SolverDef& v = s.solver;
  Json ts = v.time_step.adaptive ? Json{{"max", num(v.time_step.max)}, {"cfl", num(v.time_step.cfl)}}
                                 : Json{{"fixed", num(v.time_step.fixed)}};
  j["solver"] = {{"particle_spacing", num(v.particle_spacing)},
                 {"smoothing_ratio", num(v.smoothing_ratio)},
                 {"rest_density", num(v.rest_density)},
                 {"stiffness", num(v.stiffness)},
                 {"clamp_pressure", v.clamp_pressure},
                 {"viscosity", num(v.viscosity)},
                 {"thermal_diffusivity", num(v.thermal_diffusivity)},
                 {"cooling_rate", num(v.cooling_rate)},
                 {"mixing_diffusivity", num(v.mixing_diffusivity)},
                 {"drag", num(v.drag)},
                 {"vorticity_confinement", num(v.vorticity_confinement)},
                 {"damping", num(v.damping)},
                 {"buoyancy_scale", num(v.buoyancy_scale)},
                 {"max_speed", num(v.max_speed)},
                 {"max_particles", v.max_particles},
                 {"turbulence", {{"amplitude", num(v.turbulence.amplitude)},
                                 {"scale", num(v.turbulence.scale)},
                                 {"frequency", num(v.turbulence.frequency)},
                                 {"seed", v.turbulence.seed}}},
                 {"neighbours", v.neighbours == NeighbourMode::cell_average ? "cell_average" : "exact"},
                 {"pressure_solver", v.pressure_solver == PressureSolver::dfsph ? "dfsph" : "wcsph"},
                 {"dfsph", {{"max_density_error", num(v.dfsph.max_density_error)},
                            {"max_divergence_error", num(v.dfsph.max_divergence_error)},
                            {"max_iterations", v.dfsph.max_iterations}}},
                 {"time_step", ts}};
  Json comps = Json::object();
  for (const auto& c : s.compositions) comps[c.name] = composition_json(c);
  j["compositions"] = comps;
  Json ems = Json::array();
  for (const auto& e : s.emitters) {
    ems.push_back({{"composition", s.compositions[e.composition].name},
                   {"mode", e.mode == EmitMode::burst ? "burst" : "continuous"},
                   {"shape", shape_json(e.shape)},
                   {"rate", num(e.rate)},
                   {"velocity", vec(e.velocity)},
                   {"velocity_jitter", num(e.velocity_jitter)},
                   {"position_jitter", num(e.position_jitter)},
                   {"temperature", num(e.temperature)},
                   {"lifetime", num(e.lifetime)},
                   {"start", e.start},
                   {"stop", std::isinf(e.stop) ? Json(nullptr) : Json(e.stop)},
                   {"seed", e.seed}});
  }
  j["emitters"] = ems;
  Json cols = Json::array();
  for (const auto& c : s.colliders) {
    cols.push_back(collider_json(c));
  }
  j["colliders"] = cols;
  j["output"] = {{"fps", num(s.output.fps)},
                 {"frames", s.output.frames},
                 {"preview_every", s.output.preview_every},
                 {"preview_size", {s.output.preview_width, s.output.preview_height}},
                 {"preview_color", s.output.preview_color == PreviewColor::composition ? "composition" : "temperature"},
                 {"checkpoint_every", s.output.checkpoint_every},
                 {"render", render_json(s.output.render)},
                 {"export", export_json(s.output.exports)}};
  return j.dump(2) + "\n";
}

}  // namespace wisp
