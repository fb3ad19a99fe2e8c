#include "scene/load_pictures.h"

#include <cmath>

#include <fmt/format.h>

namespace wisp {

std::pair<int, int> read_pixel_size(const Json& j, const std::string& p) {
  if (!j.is_array() || j.size() != 2) {
    throw SceneError{p, fmt::format("expected [width, height] in pixels, got {}", json_kind(j))};
  }
  auto pixels = [&](std::size_t k) {
    const std::string pk = fmt::format("{}/{}", p, k);
    const double v = checked_number(j[k], pk, Range::between(16, 8192));
    if (v != std::floor(v)) throw SceneError{pk, fmt::format("expected a whole number of pixels, got {}", j[k].dump())};
    return static_cast<int>(v);
  };
  return {pixels(0), pixels(1)};
}

namespace {

void read_camera(ObjectReader& r, CameraDef& c) {
  const Json* j = r.child("camera");
  if (!j) return;
  ObjectReader cr(*j, r.child_pointer("camera"));
  c.set = true;
  for (const char* key : {"position", "target"}) {
    if (!cr.has(key)) cr.fail(key, "missing: a camera needs its position and target ([x, y, z] in m)");
  }
  c.position = cr.vec3("position", c.position);
  c.target = cr.vec3("target", c.target);
  c.fov = cr.real("fov", c.fov, Range::between(1, 170));
  cr.finish();
  if (length(c.position - c.target) <= 0) {
    throw SceneError{r.child_pointer("camera"), "the camera's position and target are the same point"};
  }
}

void read_light(ObjectReader& r, RenderDef& d) {
  const Json* j = r.child("light");
  if (!j) return;
  ObjectReader lr(*j, r.child_pointer("light"));
  d.light = lr.string("type", "directional", {"directional", "point"}) == "point" ? LightType::point
                                                                                : LightType::directional;
  d.light_direction = lr.vec3("direction", d.light_direction);
  if (length(d.light_direction) <= 0) lr.fail("direction", "expected a non-zero direction");
  d.light_position = lr.vec3("position", d.light_position);
  d.light_color = lr.vec3("color", d.light_color, Range::between(0, 1));
  d.light_intensity = lr.real("intensity", d.light_intensity, Range::between(0, 1e6));
  lr.finish();
}

}  // namespace

RenderDef read_render(const Json& j, const std::string& pointer) {
  RenderDef d;
  ObjectReader r(j, pointer);
  d.enabled = r.boolean("enabled", d.enabled);
  d.every = static_cast<int>(r.integer("every", d.every, Range::between(1, 1e7)));
  if (const Json* sz = r.child("size")) std::tie(d.width, d.height) = read_pixel_size(*sz, r.child_pointer("size"));
  read_camera(r, d.camera);
  read_light(r, d);
  if (const Json* sky = r.child("sky")) {
    ObjectReader sr(*sky, r.child_pointer("sky"));
    d.sky_color = sr.vec3("color", d.sky_color, Range::between(0, 1));
    d.sky_intensity = sr.real("intensity", d.sky_intensity, Range::between(0, 1e6));
    sr.finish();
  }
  d.background = r.vec3("background", d.background, Range::between(0, 1));
  d.ground = r.boolean("ground", d.ground);
  d.ground_color = r.vec3("ground_color", d.ground_color, Range::between(0, 1));
  d.voxel = r.real("voxel", d.voxel, Range::between(0, 10));
  d.step = r.real("step", d.step, Range::between(0.05, 4));
  d.shadows = r.boolean("shadows", d.shadows);
  d.video = r.string("video", "", {"", "mp4", "gif"});
  r.finish();
  return d;
}

ExportDef read_export(const Json& j, const std::string& pointer) {
  ExportDef d;
  ObjectReader r(j, pointer);
  d.vdb = r.boolean("vdb", d.vdb);
  d.vtk = r.boolean("vtk", d.vtk);
  d.vtk_kind = r.string("vtk_format", "vtp", {"vtp", "vtu"}) == "vtu" ? VtkKind::unstructured : VtkKind::polydata;
  d.every = static_cast<int>(r.integer("every", d.every, Range::between(1, 1e7)));
  d.voxel = r.real("voxel", d.voxel, Range::between(0, 10));
  r.finish();
  return d;
}

}  // namespace wisp
