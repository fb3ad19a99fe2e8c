#pragma once
// Axis-aligned boxes, for collider bounds and the grid cells they touch.

#include <algorithm>
#include <limits>

#include "wisp/vec3.h"

namespace wisp {

struct Aabb {
  Vec3 lo{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
          std::numeric_limits<float>::infinity()};
  Vec3 hi{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
          -std::numeric_limits<float>::infinity()};

  static Aabb everything() {
    constexpr float big = std::numeric_limits<float>::max();
    return {{-big, -big, -big}, {big, big, big}};
  }
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  void add(Vec3 p) { lo = cwise_min(lo, p); hi = cwise_max(hi, p); }
  Aabb grown(float r) const { return empty() ? *this : Aabb{lo - Vec3{r, r, r}, hi + Vec3{r, r, r}}; }
  bool overlaps(const Aabb& o) const {
    return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y && lo.z <= o.hi.z && o.lo.z <= hi.z;
  }
  bool contains(Vec3 p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};

inline Aabb intersection(const Aabb& a, const Aabb& b) { return {cwise_max(a.lo, b.lo), cwise_min(a.hi, b.hi)}; }
inline Aabb union_of(const Aabb& a, const Aabb& b) { return {cwise_min(a.lo, b.lo), cwise_max(a.hi, b.hi)}; }

}  // namespace wisp
