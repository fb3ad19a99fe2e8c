#pragma once
// Unit quaternions for collider orientations and their motion. Scenes give a
// rotation as an axis and an angle, as Euler angles or as a quaternion; all
// are stored as a quaternion (w, x, y, z).

#include "wisp/vec3.h"

namespace wisp {

struct Quat {
  float w = 1, x = 0, y = 0, z = 0;
  constexpr bool operator==(const Quat&) const = default;
};

// Rotation by `degrees` about `axis` (any non-zero length), right-handed.
Quat quat_from_axis_angle(Vec3 axis, float degrees);
// Euler angles in degrees, applied about the fixed x, then y, then z axes
// (the same as about the body's z, y', x'' in that order).
Quat quat_from_euler(Vec3 degrees);
Quat operator*(Quat a, Quat b);  // a after b
Quat conjugate(Quat q);
Quat normalized(Quat q);
Vec3 rotate(Quat q, Vec3 v);
// Spherical interpolation along the shorter arc, t in [0, 1].
Quat slerp(Quat a, Quat b, float t);
// The rotation vector (axis times angle in radians) of q.
Vec3 rotation_vector(Quat q);

}  // namespace wisp
