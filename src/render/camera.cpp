// The camera every picture uses (wisp/camera.h), and the default framing of
// a domain that previews, renders and the viewer share.
#include "wisp/camera.h"

#include <cmath>

namespace wisp {
namespace {

constexpr float kPi = 3.14159265358979f;

}  // namespace

Framing default_framing(Vec3 lo, Vec3 hi) {
  Framing f;
  f.target = (lo + hi) * 0.5f;
  const float radius = 0.5f * length(hi - lo);
  // 5% beyond the distance at which the bounding sphere just fills the view.
  const float dist = radius / std::tan(0.5f * f.fov) * 1.05f;
  f.eye = f.target + normalized(Vec3{0.35f, 0.3f, 1.0f}) * dist;
  return f;
}

Camera look_along(Vec3 eye, Vec3 forward, float fov_radians, int width, int height) {
  Camera c;
  c.eye = eye;
  c.forward = forward;
  c.right = cross(forward, Vec3{0, 1, 0});
  if (length(c.right) < 1e-6f) c.right = cross(forward, Vec3{0, 0, -1});
  c.right = normalized(c.right);
  c.up = cross(c.right, forward);
  c.width = width;
  c.height = height;
  c.focal = 0.5f * static_cast<float>(height) / std::tan(0.5f * fov_radians);
  return c;
}

Camera framed_camera(const Framing& framing, int width, int height) {
  return look_along(framing.eye, normalized(framing.target - framing.eye), framing.fov, width, height);
}

Camera resolve_camera(const CameraDef& camera, const DomainDef& domain, int width, int height) {
  if (camera.set) {
    return look_along(camera.position, normalized(camera.target - camera.position), camera.fov * kPi / 180.0f,
                      width, height);
  }
  return framed_camera(default_framing(domain.min, domain.max), width, height);
}

}  // namespace wisp
