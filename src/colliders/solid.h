#pragma once
// A collider's shape compiled from its ShapeDef tree into flat nodes, so the
// collide stage evaluates it with a switch over node types: no virtual call
// and no allocation per query.
//
// Each node has a pose (rotation, uniform scale, translation) from its
// parent's frame to its own; a node's distance is scale * (its local shape's
// distance at the point taken into its frame). Primitives are exact signed
// distances. The combinations are exact outside and bounds inside (union is
// min, intersection max, difference max(a, -b)): never more than the true
// distance, which is what a conservative collision test needs.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "colliders/aabb.h"
#include "colliders/mesh_sdf.h"
#include "wisp/error.h"
#include "wisp/quat.h"
#include "wisp/scene.h"

namespace wisp {

// Parent frame -> node frame: local = conjugate(rotation) * (p - translation) / scale.
struct Pose {
  Quat rotation;
  bool turns = false;  // rotation is not the identity (most shapes are not rotated: skip it)
  Vec3 translation{0, 0, 0};
  float scale = 1;
  Vec3 to_local(Vec3 p) const;
  Vec3 to_parent(Vec3 local) const;
};

struct SolidNode {
  ShapeType type = ShapeType::sphere;
  Pose pose;
  Vec3 normal{0, 1, 0};     // plane, in the node's frame
  Vec3 size{0, 0, 0};       // box
  float radius = 0, top_radius = 0, tube_radius = 0, height = 0, thickness = 0;
  bool capped = true;
  int open_axis = -1;       // shell: 0..2 for x, y, z, or -1 (closed)
  float open_sign = 1;      // shell: +1 for "+x", -1 for "-x"
  uint32_t first_child = 0, child_count = 0;  // into Solid::children
  int32_t mesh = -1;        // into Solid::meshes
  Aabb local_bounds;        // of the node's solid in its own frame (before pose)
};

class Solid {
 public:
  // Reads a mesh file (.obj or .stl). The engine reads no files itself: the
  // scene layer passes its reader (load_mesh_file, wisp/mesh.h) in.
  using MeshReader = Expected<TriangleMesh> (*)(const std::string& path);
  // Compiles `shape` (a collider shape; thickness and voxel already resolved).
  // Meshes are read by `read` from shape.file, resolved against `folder`;
  // errors name the file and line, or `pointer` for the shape.
  static Expected<Solid> build(const ShapeDef& shape, const std::string& folder, float band, MeshReader read);
  // For shapes without meshes (tests, previews). It has no error to return,
  // so a mesh node, whose file it does not read, becomes a point (a sphere of
  // radius 0) rather than stopping the program.
  static Solid build_analytic(const ShapeDef& shape);

  // Signed distance in the collider's rest frame, negative inside.
  float distance(Vec3 p) const { return node_distance(0, p); }
  // Unit outward normal at the surface point nearest p (central differences
  // of distance, step `eps`).
  Vec3 normal(Vec3 p, float eps) const;
  // Bounds of the solid at rest; Aabb::everything() for an unbounded one (a plane).
  Aabb bounds() const { return bounds_; }
  bool has_mesh() const { return !meshes_.empty(); }

  // The solid as an intersection of faces, for the wall density map, which
  // combines faces by the product rule (physics/boundary_density.h): a box's
  // six face planes, a capped cylinder's side and caps, each a signed
  // distance and outward unit normal (rest frame); any other solid is one
  // face, its distance and normal. At most kMaxFaces.
  struct Face {
    float distance;
    Vec3 normal;
  };
  static constexpr int kMaxFaces = 6;
  int faces(Vec3 p, float eps, Face* out) const;

 private:
  float node_distance(uint32_t node, Vec3 p) const;
  float primitive_distance(const SolidNode& n, Vec3 local) const;
  float combination_distance(const SolidNode& n, Vec3 local) const;
  float union_depth(const SolidNode& n, Vec3 local) const;
  Vec3 node_normal(uint32_t node, Vec3 p) const;
  uint32_t add(const ShapeDef& shape);
  // Fills local_bounds of `node` and everything below it (meshes must be
  // built first); returns the node's bounds in its parent's frame.
  Aabb finish_bounds(uint32_t node);
  Aabb primitive_bounds(const SolidNode& n) const;

  std::vector<SolidNode> nodes_;  // nodes_[0] is the root
  std::vector<uint32_t> children_;
  // Shared: a mesh's field is built once per file and options (solid.cpp's
  // cache), however many solids and worlds use it.
  std::vector<std::shared_ptr<const MeshSdf>> meshes_;
  Aabb bounds_;
  float band_ = 0;  // m, how far from the surface distances must be exact (build's band)
};

}  // namespace wisp
