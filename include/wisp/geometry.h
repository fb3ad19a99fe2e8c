#pragma once
// Colliders as pictures need them: the signed distance and normal of each
// collider's surface at any time, its bounds, and a triangle mesh of its
// surface, for the renderer and the viewer. Made from the compiled scene
// alone, so a finished run's colliders can be drawn at any of its frames.

#include <cstdint>
#include <memory>
#include <vector>

#include "wisp/compiled_scene.h"
#include "wisp/quat.h"
#include "wisp/scene.h"

namespace wisp {

// A triangle mesh: positions and unit normals per vertex, three indices per
// triangle, wound counter-clockwise seen from outside the solid.
struct SurfaceMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<uint32_t> indices;
};

// Where a collider is at a time: world = pivot + translation + rotation * (rest - pivot).
struct ColliderPlacement {
  Quat rotation;
  Vec3 translation{0, 0, 0};
  Vec3 pivot{0, 0, 0};
  Vec3 to_world(Vec3 rest) const { return pivot + translation + rotate(rotation, rest - pivot); }
  Vec3 normal_to_world(Vec3 n) const { return rotate(rotation, n); }
};

class SceneGeometry {
 public:
  // The scene's colliders, posed at t = 0; their solids are the compiled
  // scene's (a mesh's distance field is shared, not built again).
  explicit SceneGeometry(const CompiledScene& scene);
  SceneGeometry();
  ~SceneGeometry();
  SceneGeometry(SceneGeometry&&) noexcept;
  SceneGeometry& operator=(SceneGeometry&&) noexcept;

  std::size_t size() const;
  // Poses every collider at time t (s); until called, they are at t = 0.
  void set_time(double t);
  ColliderPlacement placement(std::size_t c) const;
  // A container holds the fluid inside its solid; pictures draw it so that
  // what it holds shows.
  bool container(std::size_t c) const;
  // Signed distance from p (world) to collider c's solid: negative inside the
  // solid, whatever its role (a container's wall is the solid).
  float distance(std::size_t c, Vec3 p) const;
  // Unit outward normal of c's solid at the surface point nearest p.
  Vec3 normal(std::size_t c, Vec3 p) const;
  // The smallest distance over all colliders (a large value when there are none).
  float distance(Vec3 p) const;
  // Bounds (world, now) of c's solid clipped to `clip` (unbounded planes).
  void bounds(std::size_t c, Vec3 clip_lo, Vec3 clip_hi, Vec3& lo, Vec3& hi) const;
  // c's surface in its rest frame, within [clip_lo, clip_hi] (rest frame),
  // tessellated on a grid of about `resolution` cells along its longest side.
  SurfaceMesh rest_mesh(std::size_t c, Vec3 clip_lo, Vec3 clip_hi, int resolution) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> p_;
};

}  // namespace wisp
