#pragma once
// A 4x4 matrix in the column-major layout OpenGL reads, with the few
// operations the viewer's camera needs. Header-only so that tests can do the
// same projection the shaders do without linking any GL code.

#include <array>
#include <cmath>

#include "wisp/vec3.h"

namespace wisp::viewer {

struct Vec4 {
  float x = 0, y = 0, z = 0, w = 0;
};

struct Mat4 {
  std::array<float, 16> m{};  // m[col * 4 + row]

  float& at(int row, int col) { return m[index(row, col)]; }
  float at(int row, int col) const { return m[index(row, col)]; }
  static std::size_t index(int row, int col) {
    return static_cast<std::size_t>(col) * 4 + static_cast<std::size_t>(row);
  }
  const float* data() const { return m.data(); }

  static Mat4 identity() {
    Mat4 r;
    for (int i = 0; i < 4; ++i) r.at(i, i) = 1;
    return r;
  }
};

inline Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a.at(row, k) * b.at(k, col);
      r.at(row, col) = s;
    }
  }
  return r;
}

inline Vec4 operator*(const Mat4& a, Vec4 v) {
  auto row = [&](int r) { return a.at(r, 0) * v.x + a.at(r, 1) * v.y + a.at(r, 2) * v.z + a.at(r, 3) * v.w; };
  return {row(0), row(1), row(2), row(3)};
}

// A right-handed view matrix: the camera at `eye` looks at `target`, `up`
// roughly up (it must not be parallel to the view direction).
inline Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 f = normalized(target - eye);
  const Vec3 s = normalized(cross(f, up));
  const Vec3 u = cross(s, f);
  Mat4 r = Mat4::identity();
  r.at(0, 0) = s.x; r.at(0, 1) = s.y; r.at(0, 2) = s.z; r.at(0, 3) = -dot(s, eye);
  r.at(1, 0) = u.x; r.at(1, 1) = u.y; r.at(1, 2) = u.z; r.at(1, 3) = -dot(u, eye);
  r.at(2, 0) = -f.x; r.at(2, 1) = -f.y; r.at(2, 2) = -f.z; r.at(2, 3) = dot(f, eye);
  return r;
}

// OpenGL's perspective projection (clip z in -w..w); fov_y in radians.
inline Mat4 perspective(float fov_y, float aspect, float z_near, float z_far) {
  const float f = 1.0f / std::tan(0.5f * fov_y);
  Mat4 r;
  r.at(0, 0) = f / aspect;
  r.at(1, 1) = f;
  r.at(2, 2) = (z_far + z_near) / (z_near - z_far);
  r.at(2, 3) = 2.0f * z_far * z_near / (z_near - z_far);
  r.at(3, 2) = -1.0f;
  return r;
}

// world = translation + pivot + rotation * (rest - pivot), as a matrix, with
// the rotation given by its three rotated unit axes.
inline Mat4 rigid_transform(Vec3 ex, Vec3 ey, Vec3 ez, Vec3 offset) {
  Mat4 r = Mat4::identity();
  r.at(0, 0) = ex.x; r.at(1, 0) = ex.y; r.at(2, 0) = ex.z;
  r.at(0, 1) = ey.x; r.at(1, 1) = ey.y; r.at(2, 1) = ey.z;
  r.at(0, 2) = ez.x; r.at(1, 2) = ez.y; r.at(2, 2) = ez.z;
  r.at(0, 3) = offset.x; r.at(1, 3) = offset.y; r.at(2, 3) = offset.z;
  return r;
}

}  // namespace wisp::viewer
