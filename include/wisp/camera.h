#pragma once
// The one camera of every picture wisp makes: previews, renders and the
// viewer's first view. A pinhole camera, and the default framing of a domain
// that all three start from, so that a preview, a render and the viewer
// show a run from the same place.

#include "wisp/scene.h"
#include "wisp/vec3.h"

namespace wisp {

// A pinhole camera. Pixel coordinates run from (0, 0), the top-left corner
// of the image, to (width, height); pixel (x, y) has its centre at
// (x + 0.5, y + 0.5).
struct Camera {
  Vec3 eye{0, 0, 0};        // m
  Vec3 forward{0, 0, -1};   // unit, the view direction
  Vec3 right{1, 0, 0};      // unit, image x
  Vec3 up{0, 1, 0};         // unit, image -y
  float focal = 1;          // px, distance from the eye to the image plane
  int width = 1, height = 1;  // px

  // Unit direction of the ray through pixel coordinates (px, py).
  Vec3 direction(float px, float py) const {
    return normalized(forward * focal + right * (px - 0.5f * static_cast<float>(width)) +
                      up * (0.5f * static_cast<float>(height) - py));
  }
  // Pixel coordinates of p and its depth along `forward` (m); false when p
  // is not in front of the camera.
  bool project(Vec3 p, float& px, float& py, float& depth) const {
    const Vec3 d = p - eye;
    depth = dot(d, forward);
    if (depth <= 1e-6f) return false;
    px = 0.5f * static_cast<float>(width) + focal * dot(d, right) / depth;
    py = 0.5f * static_cast<float>(height) - focal * dot(d, up) / depth;
    return true;
  }
  bool project(Vec3 p, float& px, float& py) const {
    float depth;
    return project(p, px, py, depth);
  }
};

// Where a camera stands and what it looks at.
struct Framing {
  Vec3 eye{0, 0, 1};     // m
  Vec3 target{0, 0, 0};  // m
  float fov = 0.7f;      // rad, vertical field of view
};

// The default view of the box lo..hi: from in front of it (+z), a little
// above and to the right, the box's bounding sphere filling the vertical
// field of view. Previews, renders without output.render.camera and the
// viewer's first view all use it.
Framing default_framing(Vec3 lo, Vec3 hi);

// A camera at `eye` looking along `forward` (unit). The image's up is the
// world's +y projected; looking straight up or down, where +y gives no
// direction, the image's up is -z.
Camera look_along(Vec3 eye, Vec3 forward, float fov_radians, int width, int height);
Camera framed_camera(const Framing& framing, int width, int height);

// The camera of `camera`, or, when it is not set, default_framing() of the domain.
Camera resolve_camera(const CameraDef& camera, const DomainDef& domain, int width, int height);

}  // namespace wisp
