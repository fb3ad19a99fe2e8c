#include "wisp/quat.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wisp {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

constexpr float quat_dot(Quat a, Quat b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

Quat scaled(Quat q, float s) { return {q.w * s, q.x * s, q.y * s, q.z * s}; }

Quat sum(Quat a, Quat b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }

}  // namespace

Quat quat_from_axis_angle(Vec3 axis, float degrees) {
  const Vec3 n = normalized(axis);
  // A zero axis names no rotation; the identity is the only safe reading.
  if (n == Vec3{}) return {};
  const float half = degrees * (kPi / 360.0f);
  const float s = std::sin(half);
  return {std::cos(half), n.x * s, n.y * s, n.z * s};
}

Quat quat_from_euler(Vec3 degrees) {
  // Fixed axes x, then y, then z: the last applied is leftmost.
  const Quat qx = quat_from_axis_angle({1, 0, 0}, degrees.x);
  const Quat qy = quat_from_axis_angle({0, 1, 0}, degrees.y);
  const Quat qz = quat_from_axis_angle({0, 0, 1}, degrees.z);
  return qz * (qy * qx);
}

Quat operator*(Quat a, Quat b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Quat conjugate(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }

Quat normalized(Quat q) {
  const float l = std::sqrt(quat_dot(q, q));
  return l > 0 ? scaled(q, 1.0f / l) : Quat{};
}

Vec3 rotate(Quat q, Vec3 v) {
  // v + 2w (u x v) + 2 u x (u x v): the sandwich q v q* without forming it.
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0f * cross(u, v);
  return v + q.w * t + cross(u, t);
}

Quat slerp(Quat a, Quat b, float t) {
  float c = quat_dot(a, b);
  // q and -q are the same rotation; flipping b takes the shorter arc.
  if (c < 0) {
    b = scaled(b, -1.0f);
    c = -c;
  }
  // Nearly parallel: sin(theta) would divide by almost zero, and the arc is
  // so short that a straight blend is indistinguishable.
  if (c > 0.9995f) return normalized(sum(scaled(a, 1.0f - t), scaled(b, t)));
  const float theta = std::acos(std::min(c, 1.0f));
  const float inv_sin = 1.0f / std::sin(theta);
  const float wa = std::sin((1.0f - t) * theta) * inv_sin;
  const float wb = std::sin(t * theta) * inv_sin;
  return normalized(sum(scaled(a, wa), scaled(b, wb)));
}

Vec3 rotation_vector(Quat q) {
  q = normalized(q);
  // Choosing w >= 0 keeps the angle in [0, pi].
  if (q.w < 0) q = scaled(q, -1.0f);
  const Vec3 u{q.x, q.y, q.z};
  const float s = length(u);
  // For a tiny angle, angle / sin(angle / 2) -> 2, and dividing by s is unsafe.
  if (s < 1e-7f) return 2.0f * u;
  const float angle = 2.0f * std::atan2(s, q.w);
  return u * (angle / s);
}

}  // namespace wisp
