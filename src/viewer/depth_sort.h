#pragma once
// Back-to-front order of the particles for alpha blending: each blended
// sprite must be drawn over those behind it. A counting sort into thin
// slabs of depth, each a small fraction of a sprite's size: linear in the
// particle count (half a million sort in milliseconds). Being stable, it
// keeps the particles' own order (the simulation's grid order, which is
// spatially coherent) within a slab, which the rasteriser's caches prefer to
// a fully shuffled order.

#include <cstdint>
#include <span>
#include <vector>

#include "wisp/vec3.h"

namespace wisp::viewer {

class DepthSorter {
 public:
  // The indices of the particles (x y z triples), farthest from `eye` along
  // `forward` (unit, the view direction) first. Reuses its buffers.
  std::span<const uint32_t> sort(std::span<const float> xyz, Vec3 eye, Vec3 forward);

 private:
  std::vector<uint32_t> slab_;
  std::vector<uint32_t> start_;
  std::vector<uint32_t> order_;
};

}  // namespace wisp::viewer
