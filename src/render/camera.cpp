// The renderer's camera: the scene's own, or the previews' framing of the
// domain, so that a render and a preview of a frame show the same view.
#include <cmath>

#include "wisp/render.h"

namespace wisp {
namespace {

constexpr float kPi = 3.14159265358979f;

// A camera at `eye` looking along `forward` (unit). The image's up is the
// world's +y projected; looking straight up or down, where +y gives no
// direction, the image's up is -z.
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

}  // namespace

Camera resolve_camera(const CameraDef& camera, const DomainDef& domain, int width, int height) {
  if (camera.set) {
    return look_along(camera.position, normalized(camera.target - camera.position), camera.fov * kPi / 180.0f,
                      width, height);
  }
  // The framing of io/preview.cpp: the box's bounding sphere fills the
  // vertical field of view, seen from the front, right and above.
  const Vec3 center = (domain.min + domain.max) * 0.5f;
  const float radius = 0.5f * length(domain.max - domain.min);
  const float fov = 0.7f;
  const float dist = radius / std::tan(0.5f * fov) * 1.05f;
  const Vec3 eye = center + normalized(Vec3{0.35f, 0.3f, 1.0f}) * dist;
  return look_along(eye, normalized(center - eye), fov, width, height);
}

}  // namespace wisp
