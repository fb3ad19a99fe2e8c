#include "colliders/motion.h"

#include <algorithm>
#include <cmath>

namespace wisp {
namespace {

struct Sample {
  Quat rotation;
  Vec3 translation;
};

Sample keyframed(const MotionDef& m, double t) {
  const auto& k = m.keyframes;
  if (t <= k.front().time) return {k.front().rotation, k.front().position};
  if (t >= k.back().time) return {k.back().rotation, k.back().position};
  const auto next = std::upper_bound(k.begin(), k.end(), t, [](double v, const Keyframe& f) { return v < f.time; });
  const Keyframe& b = *next;
  const Keyframe& a = *(next - 1);
  auto u = static_cast<float>((t - a.time) / (b.time - a.time));
  if (m.interpolation == Interpolation::smooth) u = u * u * (3.0f - 2.0f * u);
  return {slerp(a.rotation, b.rotation, u), a.position + (b.position - a.position) * u};
}

}  // namespace

MotionState motion_at(const MotionDef& m, double t) {
  MotionState s;
  if (m.keyframes.empty()) {
    s.velocity = m.velocity;
    s.angular_velocity = m.angular_velocity;
    s.translation = m.velocity * static_cast<float>(t);
    const float w = length(m.angular_velocity);
    if (w > 0) {
      // Wrapped to one turn, so a long run keeps the angle's precision.
      const double angle = std::fmod(static_cast<double>(w) * t, 2.0 * 3.14159265358979323846);
      s.rotation = quat_from_axis_angle(m.angular_velocity, static_cast<float>(angle * 180.0 / 3.14159265358979323846));
    }
    return s;
  }
  const Sample now = keyframed(m, t);
  s.rotation = now.rotation;
  s.translation = now.translation;
  // Rates by a central difference: exact for linear segments away from keys,
  // and the surface velocity only shapes the contact response.
  constexpr double kEps = 1e-4;
  const Sample before = keyframed(m, t - kEps), after = keyframed(m, t + kEps);
  const auto inv = static_cast<float>(1.0 / (2.0 * kEps));
  s.velocity = (after.translation - before.translation) * inv;
  s.angular_velocity = rotation_vector(after.rotation * conjugate(before.rotation)) * inv;
  return s;
}

}  // namespace wisp
