// Scene file -> ColliderDef: shapes, materials, motion.
#include "scene/load_colliders.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "scene/param_walk.h"
#include "wisp/presets.h"

namespace wisp {
namespace {

constexpr int kMaxShapeDepth = 12;  // combinations nested deeper than this are refused

std::vector<std::string> collider_shape_names() {
  std::vector<std::string> names;
  for (const auto& k : params::collider_shapes()) names.emplace_back(k.name);
  return names;
}

Vec3 unit_direction(ObjectReader& r, std::string_view key, Vec3 def) {
  const Vec3 n = r.vec3(key, def);
  const float l = length(n);
  if (l < 1e-6f) r.fail(key, "expected a non-zero direction [x, y, z]");
  return std::abs(l - 1.0f) <= 1e-6f ? n : normalized(n);  // a unit one is kept, so it reads back as itself
}

std::string shape_choices() {
  std::string names;
  for (const auto& n : collider_shape_names()) names += (names.empty() ? "\"" : ", \"") + n + "\"";
  return names;
}

// Meshes are found relative to the scene's folder and stored as absolute
// paths, so the resolved scene written into the output folder still finds them.
std::string mesh_path(const std::string& file, std::string_view origin) {
  namespace fs = std::filesystem;
  fs::path p(file);
  if (p.is_relative()) {
    const fs::path scene(origin);
    const bool from_file = origin != "<string>" && scene.has_parent_path();
    p = (from_file ? scene.parent_path() : fs::path()) / p;
  }
  return fs::absolute(p).lexically_normal().string();
}

ShapeDef read_collider_shape(const Json& j, const std::string& ptr, std::string_view origin, int depth);

std::vector<ShapeDef> read_children(ObjectReader& r, std::string_view origin, int depth, std::size_t least,
                                    std::size_t most) {
  const Json* c = r.child("children");
  const std::string ptr = r.child_pointer("children");
  if (!c) r.fail("children", fmt::format("missing; expected an array of {} shape{}", least, least > 1 ? "s or more" : ""));
  if (!c->is_array() || c->size() < least || c->size() > most) {
    const std::string count = least == most ? fmt::format("exactly {}", least) : fmt::format("at least {}", least);
    throw SceneError{ptr, fmt::format("expected an array of {} shape{}, got {}", count, least == 1 && most == 1 ? "" : "s",
                                      c->is_array() ? fmt::format("{} entr{}", c->size(), c->size() == 1 ? "y" : "ies")
                                                    : json_kind(*c))};
  }
  std::vector<ShapeDef> out;
  for (std::size_t k = 0; k < c->size(); ++k) {
    out.push_back(read_collider_shape((*c)[k], fmt::format("{}/{}", ptr, k), origin, depth + 1));
  }
  return out;
}

// Its type, then the keys of its type's table.
ShapeDef read_collider_shape(const Json& j, const std::string& ptr, std::string_view origin, int depth) {
  if (depth > kMaxShapeDepth) {
    throw SceneError{ptr, fmt::format("shapes nested more than {} deep", kMaxShapeDepth)};
  }
  ObjectReader r(j, ptr);
  if (!r.has("type")) r.fail("type", "missing; expected one of " + shape_choices());
  const params::ShapeKind& kind = *params::find_shape(params::collider_shapes(), r.string("type", "", collider_shape_names()));
  ShapeDef s;
  s.type = kind.type;
  read_params(r, *kind.keys, &s, [&](const params::Param& p) {
    if (p.key == "rotation") {
      if (const Json* rot = r.child(p.key)) s.rotation = read_rotation(*rot, r.child_pointer(p.key));
      return true;
    }
    if (p.key == "children") {
      const bool one = s.type == ShapeType::shell;
      s.children = read_children(r, origin, depth, one ? 1 : 2, one ? 1 : 64);
      return true;
    }
    if (is<&ShapeDef::normal>(p)) {
      s.normal = unit_direction(r, p.key, s.normal);
      return true;
    }
    if (is<&ShapeDef::file>(p)) {
      const std::string file = r.string(p.key, "");
      if (file.empty()) r.fail(p.key, "missing; expected the path of a .obj or .stl file");
      s.file = mesh_path(file, origin);
      return true;
    }
    if (is<&ShapeDef::thickness>(p) && s.type == ShapeType::cylinder) return s.capped;  // an open tube's wall only
    if (is<&ShapeDef::tube_radius>(p)) {
      read_param(r, p, &s);
      if (s.tube_radius > s.radius) {
        r.fail(p.key, fmt::format("{:g} m is larger than the ring's radius {:g} m", s.tube_radius, s.radius));
      }
      return true;
    }
    return false;
  });
  r.finish();
  return s;
}

// A thickness or voxel of 0 means "from the particle spacing".
void resolve_sizes(ShapeDef& s, float spacing) {
  const bool has_wall = s.type == ShapeType::shell || s.type == ShapeType::mesh ||
                        (s.type == ShapeType::cylinder && !s.capped);
  if (has_wall && s.thickness == 0) s.thickness = spacing;
  if (s.type == ShapeType::mesh && s.voxel == 0) s.voxel = 0.5f * spacing;
  for (ShapeDef& c : s.children) resolve_sizes(c, spacing);
}

// The material's keys sit in the collider's object, beside "material" (the preset).
MaterialDef read_material(ObjectReader& r, const params::Param& preset, const AmbientDef& ambient) {
  MaterialDef m = find_material_preset("default")->material;
  if (r.has(preset.key)) m = find_material_preset(r.string(preset.key, "", allowed_names(preset)))->material;
  read_params(r, params::material_table(), &m, [&](const params::Param& p) {
    if (!is<&MaterialDef::temperature>(p)) return false;
    read_param(r, p, &m);
    if (m.temperature == 0) m.temperature = ambient.temperature;
    return true;
  });
  return m;
}

std::vector<Keyframe> read_keyframes(const Json& j, const std::string& ptr) {
  if (!j.is_array() || j.empty()) {
    throw SceneError{ptr, fmt::format("expected a non-empty array of keyframes, got {}", j.is_array() ? "an empty one" : json_kind(j))};
  }
  if (j.size() > 10000) throw SceneError{ptr, fmt::format("{} keyframes; at most 10000", j.size())};
  std::vector<Keyframe> out;
  for (std::size_t k = 0; k < j.size(); ++k) {
    ObjectReader r(j[k], fmt::format("{}/{}", ptr, k));
    Keyframe f;
    if (!r.has("time")) r.fail("time", "missing; expected the keyframe's time in seconds");
    f.time = r.number("time", 0, out.empty() ? Range::at_least(0) : Range::above(out.back().time));
    f.position = r.vec3("position", f.position);
    if (const Json* rot = r.child("rotation")) f.rotation = read_rotation(*rot, r.child_pointer("rotation"));
    r.finish();
    out.push_back(f);
  }
  return out;
}

MotionDef read_motion(ObjectReader& parent, Vec3 center) {
  MotionDef m;
  m.pivot = center;
  const Json* j = parent.child("motion");
  if (!j) return m;
  ObjectReader r(*j, parent.child_pointer("motion"));
  read_params(r, params::motion_table(), &m, [&](const params::Param& p) {
    if (is<&MotionDef::pivot>(p)) {
      if (r.has(p.key)) {
        read_param(r, p, &m);
        m.pivot_set = true;
      }
      return true;
    }
    if (p.key != "keyframes") return false;
    if (const Json* k = r.child(p.key)) {
      m.keyframes = read_keyframes(*k, r.child_pointer(p.key));
      if (m.velocity != Vec3{} || m.angular_velocity != Vec3{}) {
        r.fail(p.key, "given with velocity or angular_velocity; a motion is one or the other");
      }
    }
    return true;
  });
  r.finish();
  return m;
}

}  // namespace

Quat read_rotation(const Json& j, const std::string& ptr) {
  ObjectReader r(j, ptr);
  int given = 0;
  for (const char* form : {"axis", "euler", "quaternion"}) given += r.has(form) ? 1 : 0;
  if (given != 1) {
    throw SceneError{ptr, "expected one of {\"axis\": [x, y, z], \"angle\": degrees}, {\"euler\": [x, y, z]} or "
                          "{\"quaternion\": [w, x, y, z]}"};
  }
  Quat q;
  if (r.has("axis")) {
    const Vec3 axis = unit_direction(r, "axis", {0, 1, 0});
    q = quat_from_axis_angle(axis, r.real("angle", 0));
  } else if (r.has("euler")) {
    q = quat_from_euler(r.vec3("euler", {}));
  } else {
    const Json* c = r.child("quaternion");
    const std::string p = r.child_pointer("quaternion");
    if (!c->is_array() || c->size() != 4) throw SceneError{p, fmt::format("expected [w, x, y, z], got {}", json_kind(*c))};
    float v[4];
    for (std::size_t k = 0; k < 4; ++k) v[k] = checked_float((*c)[k], fmt::format("{}/{}", p, k), Range::between(-1, 1));
    q = {v[0], v[1], v[2], v[3]};
    const float n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (n < 1e-6f) throw SceneError{p, "expected a non-zero quaternion"};
    if (std::abs(n - 1.0f) > 1e-6f) q = normalized(q);  // a unit one is kept, so it reads back as itself
  }
  r.finish();
  return q;
}

std::vector<ColliderDef> read_colliders(ObjectReader& root, const SolverDef& solver, const AmbientDef& ambient,
                                        std::string_view origin) {
  std::vector<ColliderDef> out;
  const Json* j = root.child("colliders");
  if (!j) return out;
  const std::string ptr = root.child_pointer("colliders");
  if (!j->is_array()) throw SceneError{ptr, fmt::format("expected an array of colliders, got {}", json_kind(*j))};
  // A particle records the porous collider it is passing through in one byte.
  constexpr std::size_t kMaxColliders = 250;
  if (j->size() > kMaxColliders) {
    throw SceneError{ptr, fmt::format("{} colliders; at most {} (combine shapes with \"union\")", j->size(), kMaxColliders)};
  }
  for (std::size_t k = 0; k < j->size(); ++k) {
    ObjectReader r((*j)[k], fmt::format("{}/{}", ptr, k));
    ColliderDef c;
    read_params(r, params::collider_table(), &c, [&](const params::Param& p) {
      if (p.key == "shape") {
        const Json* s = r.child(p.key);
        if (!s) r.fail(p.key, "missing; expected a shape such as {\"type\": \"box\", \"center\": [...], \"size\": [...]}");
        c.shape = read_collider_shape(*s, r.child_pointer(p.key), origin, 0);
        resolve_sizes(c.shape, solver.particle_spacing);
        return true;
      }
      if (p.key == "material") {
        c.material = read_material(r, p, ambient);
        return true;
      }
      if (p.sub == &params::material_table()) return true;  // read with the preset above
      if (p.sub == &params::motion_table()) {
        c.motion = read_motion(r, c.shape.center);
        return true;
      }
      return false;
    });
    r.finish();
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace wisp
