#include "scene/load_pictures.h"

#include <cmath>

#include <fmt/format.h>

#include "scene/param_walk.h"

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

void read_camera(ObjectReader& r, const params::Param& row, CameraDef& c) {
  const Json* j = r.child(row.key);
  if (!j) return;
  ObjectReader cr(*j, r.child_pointer(row.key));
  c.set = true;
  for (const params::Param& p : row.sub->params) {
    if (p.has(params::kRequired) && !cr.has(p.key)) {
      cr.fail(p.key, "missing: a camera needs its position and target ([x, y, z] in m)");
    }
  }
  read_params(cr, *row.sub, &c);
  cr.finish();
  if (length(c.position - c.target) <= 0) {
    throw SceneError{r.child_pointer(row.key), "the camera's position and target are the same point"};
  }
}

void read_light(ObjectReader& r, const params::Param& row, RenderDef& d) {
  const Json* j = r.child(row.key);
  if (!j) return;
  ObjectReader lr(*j, r.child_pointer(row.key));
  read_params(lr, *row.sub, &d, [&](const params::Param& p) {
    if (!is<&RenderDef::light_direction>(p)) return false;
    read_param(lr, p, &d);
    if (length(d.light_direction) <= 0) lr.fail(p.key, "expected a non-zero direction");
    return true;
  });
  lr.finish();
}

}  // namespace

RenderDef read_render(const Json& j, const std::string& pointer) {
  RenderDef d;
  ObjectReader r(j, pointer);
  read_params(r, params::render_table(), &d, [&](const params::Param& p) {
    if (p.key == "size") {
      if (const Json* sz = r.child(p.key)) std::tie(d.width, d.height) = read_pixel_size(*sz, r.child_pointer(p.key));
      return true;
    }
    if (p.sub == &params::camera_table()) {
      read_camera(r, p, d.camera);
      return true;
    }
    if (p.sub == &params::light_table()) {
      read_light(r, p, d);
      return true;
    }
    return false;
  });
  r.finish();
  return d;
}

}  // namespace wisp
