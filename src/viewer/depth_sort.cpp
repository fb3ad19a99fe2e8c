#include "viewer/depth_sort.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wisp::viewer {
namespace {

// Slabs across the particles' depth range: a domain a thousand sprites deep
// still puts several slabs in each sprite's depth.
constexpr uint32_t kSlabs = 4096;

}  // namespace

std::span<const uint32_t> DepthSorter::sort(std::span<const float> xyz, Vec3 eye, Vec3 forward) {
  const std::size_t n = xyz.size() / 3;
  slab_.resize(n);
  order_.resize(n);
  if (n == 0) return order_;
  const float offset = dot(eye, forward);
  auto depth = [&](std::size_t i) {
    return xyz[3 * i] * forward.x + xyz[3 * i + 1] * forward.y + xyz[3 * i + 2] * forward.z - offset;
  };
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  for (std::size_t i = 0; i < n; ++i) {
    const float d = depth(i);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  const float scale = hi > lo ? static_cast<float>(kSlabs - 1) / (hi - lo) : 0.0f;
  start_.assign(kSlabs + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    // Inverted so that the first slab is the farthest.
    const float q = std::clamp((hi - depth(i)) * scale, 0.0f, static_cast<float>(kSlabs - 1));
    slab_[i] = static_cast<uint32_t>(q);
    ++start_[slab_[i] + 1];
  }
  for (uint32_t b = 1; b <= kSlabs; ++b) start_[b] += start_[b - 1];
  for (std::size_t i = 0; i < n; ++i) order_[start_[slab_[i]]++] = static_cast<uint32_t>(i);
  return order_;
}

}  // namespace wisp::viewer
