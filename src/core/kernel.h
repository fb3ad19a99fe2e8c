#pragma once
// Cubic spline kernel (Monaghan & Lattanzio 1985) in 3D, support radius 2h.
// With q = r/h and sigma = 1/(pi h^3):
//   W(q)  = sigma { 1 - 1.5 q^2 + 0.75 q^3   (0 <= q < 1)
//                 { 0.25 (2 - q)^3           (1 <= q < 2)
//   dW/dr = sigma/h { -3 q + 2.25 q^2        (0 <= q < 1)
//                   { -0.75 (2 - q)^2        (1 <= q < 2)
// and the true Laplacian, W'' + (2/r) W' (docs/validation.md derives it):
//   lap W = sigma/h^2 { 9 (q - 1)            (0 <= q < 1)
//                     { 3 (2 - q)(q - 1) / q (1 <= q < 2)
// The original write-up's (1/(pi h^5)) {3q - 6; -3(2 - q)} is neither this nor
// W''; it does not integrate to zero.

namespace wisp {

struct CubicSpline {
  float h = 1, inv_h = 1, sigma = 0, support = 2, support2 = 4;

  CubicSpline() = default;
  explicit CubicSpline(float h_)
      : h(h_), inv_h(1.0f / h_), sigma(1.0f / (3.14159265358979f * h_ * h_ * h_)),
        support(2.0f * h_), support2(4.0f * h_ * h_) {}

  float w(float r) const {
    const float q = r * inv_h;
    if (q < 1.0f) return sigma * (1.0f - 1.5f * q * q + 0.75f * q * q * q);
    if (q < 2.0f) {
      const float t = 2.0f - q;
      return sigma * 0.25f * t * t * t;
    }
    return 0.0f;
  }

  float dw_dr(float r) const {
    const float q = r * inv_h;
    if (q < 1.0f) return sigma * inv_h * (-3.0f * q + 2.25f * q * q);
    if (q < 2.0f) {
      const float t = 2.0f - q;
      return sigma * inv_h * (-0.75f * t * t);
    }
    return 0.0f;
  }

  // (dW/dr) / r, finite at r = 0, so that grad W(d) = d * grad_factor(|d|)
  // without a division by r in the neighbour loop.
  float grad_factor(float r) const {
    const float q = r * inv_h;
    const float s = sigma * inv_h * inv_h;
    if (q < 1.0f) return s * (-3.0f + 2.25f * q);
    if (q < 2.0f) {
      const float t = 2.0f - q;
      return s * (-0.75f * t * t / q);
    }
    return 0.0f;
  }

  float laplacian(float r) const {
    const float q = r * inv_h;
    const float s = sigma * inv_h * inv_h;
    if (q < 1.0f) return s * 9.0f * (q - 1.0f);
    if (q < 2.0f) return s * 3.0f * (2.0f - q) * (q - 1.0f) / q;
    return 0.0f;
  }
};

}  // namespace wisp
