#include "colliders/outline.h"

#include <algorithm>
#include <cmath>

namespace wisp {

std::vector<Vec3> surface_points(const Collider& c, const Aabb& region, int resolution) {
  std::vector<Vec3> out;
  const Aabb r = intersection(c.bounds.grown(1e-3f), region);
  if (r.empty() || resolution < 2) return out;
  const Vec3 ext = r.hi - r.lo;
  const float step = std::max({ext.x, ext.y, ext.z}) / static_cast<float>(resolution);
  if (!(step > 0)) return out;
  const int n[3] = {static_cast<int>(ext.x / step) + 1, static_cast<int>(ext.y / step) + 1,
                    static_cast<int>(ext.z / step) + 1};
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        const Vec3 p = r.lo + Vec3{static_cast<float>(i), static_cast<float>(j), static_cast<float>(k)} * step;
        const float d = c.distance(p);
        if (std::abs(d) >= 0.5f * step) continue;
        out.push_back(p - c.normal(p, 1e-3f * step) * d);
      }
    }
  }
  return out;
}

}  // namespace wisp
