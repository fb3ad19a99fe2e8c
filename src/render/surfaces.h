#pragma once
// The opaque things in a frame: the colliders, found by sphere tracing their
// signed distances (SceneGeometry) within each one's bounds, and the ground,
// a plane at the domain's floor that reaches to the horizon. Containers are
// cut away: only the wall behind what they hold is drawn, and they cast no
// shadow.

#include <cstddef>
#include <limits>
#include <vector>

#include "wisp/geometry.h"
#include "wisp/render.h"

namespace wisp::render {

struct Box {
  Vec3 lo, hi;
};

struct Surfaces {
  const SceneGeometry* geometry = nullptr;
  std::vector<Box> bounds;      // per collider, as posed now, clipped to the render box
  bool ground = false;
  float ground_y = 0;           // m
  float ground_square = 1;      // m, edge of the ground's checker squares
  float eps = 1e-4f;            // m, a ray within this of a surface has hit it
  float inside_step = 1e-2f;    // m, the longest step inside a container
};

// The colliders as `geometry` is posed now. The bounds are clipped to the
// domain grown by half its size on every side: unbounded planes end there.
Surfaces make_surfaces(const SceneGeometry& geometry, const SceneDef& scene, const RenderDef& render);

struct SurfaceHit {
  float t = std::numeric_limits<float>::infinity();  // m along the ray
  int collider = -1;                                 // -1: the ground
};

// The nearest surface along o + t d (d unit) for t in [0, t_max].
bool nearest_surface(const Surfaces& s, Vec3 o, Vec3 d, float t_max, SurfaceHit& hit);
// Whether any surface lies along o + t d for t in (0, t_max]: a shadow ray.
bool blocked(const Surfaces& s, Vec3 o, Vec3 d, float t_max);
// The unit normal at a hit point p, facing against d (the side the ray saw).
Vec3 surface_normal(const Surfaces& s, const SurfaceHit& hit, Vec3 p, Vec3 d);

}  // namespace wisp::render
