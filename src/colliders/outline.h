#pragma once
// Points on a collider's surface, for pictures of it (previews, the viewer):
// a grid over the region, each node near the surface moved onto it.

#include <vector>

#include "colliders/collider.h"

namespace wisp {

// About `resolution` nodes along the region's longest side.
std::vector<Vec3> surface_points(const Collider& c, const Aabb& region, int resolution);

}  // namespace wisp
