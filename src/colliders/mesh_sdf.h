#pragma once
// A triangle mesh as a signed distance field sampled on a narrow-band grid
// (the collide stage reads it per particle, so a query is one trilinear
// lookup, not a search over triangles).
//
// The grid covers the mesh's bounds grown by the band (and half the
// thickness, for a shell) and one node more. Nodes within `band` of
// a triangle hold the exact distance to the nearest triangle; nodes farther
// hold +-band, so a query there returns a lower bound of the true distance,
// which is all the collide stage needs (it only acts within the band). A
// query outside the grid returns the distance to the grid's box plus the band,
// again a lower bound.
//
// The sign: a watertight mesh (every edge shared by exactly two triangles) is
// solid inside; its sign comes from the parity of ray crossings along grid
// rows, so separate closed parts must not overlap (an overlap reads as
// outside). A mesh with holes is instead a thin shell: distance to the
// surface minus half of `thickness`, so an open bowl or a single sheet is a
// wall rather than an error. Values are computed in double and stored as float.

#include <cstddef>
#include <string_view>
#include <vector>

#include "colliders/aabb.h"
#include "wisp/error.h"
#include "wisp/mesh.h"

namespace wisp {

struct MeshSdfOptions {
  float voxel = 0.01f;      // m, grid node spacing
  float band = 0.05f;       // m, exact distances within this of the surface
  float thickness = 0.01f;  // m, wall of a mesh that is not watertight
  std::size_t max_nodes = std::size_t{64} << 20;  // refused beyond this (memory)
};

class MeshSdf {
 public:
  // `origin` names the mesh in errors ("kettle.obj: ..."): an empty mesh, one
  // whose triangles all have zero area, a non-finite vertex, or a grid over
  // max_nodes are refused.
  static Expected<MeshSdf> build(const TriangleMesh& mesh, const MeshSdfOptions& options, std::string_view origin);

  // Signed distance in the mesh's frame (negative inside the solid).
  float distance(Vec3 p) const;
  bool watertight() const { return watertight_; }
  // The solid's bounds (the mesh's, grown by half the thickness of a shell).
  const Aabb& bounds() const { return bounds_; }
  std::size_t node_count() const { return values_.size(); }
  std::size_t memory_bytes() const { return values_.capacity() * sizeof(float); }

 private:
  Vec3 origin_;              // position of node (0, 0, 0)
  float voxel_ = 1, inv_voxel_ = 1, band_ = 0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<float> values_;  // x fastest
  Aabb bounds_;
  bool watertight_ = false;
};

// The exact distance from p to triangle (a, b, c) (Ericson, Real-Time
// Collision Detection 5.1.5), unsigned; for building the field and testing it.
float point_triangle_distance(Vec3 p, Vec3 a, Vec3 b, Vec3 c);

}  // namespace wisp
