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

#include <algorithm>
#include <cmath>

namespace wisp {

struct CubicSpline {
  float h = 1, inv_h = 1, sigma = 0, support = 2, support2 = 4;

  CubicSpline() = default;
  explicit CubicSpline(float h_)
      : h(h_), inv_h(1.0f / h_), sigma(1.0f / (3.14159265358979f * h_ * h_ * h_)),
        support(2.0f * h_), support2(4.0f * h_ * h_) {}

  // Branch-free forms, so that the pair loops run as vectors: with
  // t = max(2 - q, 0) and a = max(1 - q, 0), W = sigma (t^3/4 - a^3) is the
  // piecewise polynomial above on both pieces and zero beyond.
  float w(float r) const {
    const float q = r * inv_h;
    const float t = std::max(2.0f - q, 0.0f), a = std::max(1.0f - q, 0.0f);
    return sigma * (0.25f * t * t * t - a * a * a);
  }

  float dw_dr(float r) const {
    const float q = r * inv_h;
    const float t = std::max(2.0f - q, 0.0f), a = std::max(1.0f - q, 0.0f);
    return sigma * inv_h * (3.0f * a * a - 0.75f * t * t);
  }

  // (dW/dr) / r, so that grad W(d) = d * grad_factor(|d|) without a division
  // by r in the neighbour loop. At r = 0 it is 0, not its limit -3 sigma/h^2:
  // the gradient there is multiplied by d = 0 anyway, and a particle's own
  // term in a pair loop then adds exactly nothing.
  float grad_factor(float r) const {
    const float q = r * inv_h;
    const float t = std::max(2.0f - q, 0.0f), a = std::max(1.0f - q, 0.0f);
    return sigma * inv_h * inv_h * (3.0f * a * a - 0.75f * t * t) / std::max(q, 1e-12f);
  }

  float laplacian(float r) const {
    const float q = r * inv_h;
    const float s = sigma * inv_h * inv_h;
    if (q < 1.0f) return s * 9.0f * (q - 1.0f);
    if (q < 2.0f) return s * 3.0f * (2.0f - q) * (q - 1.0f) / q;
    return 0.0f;
  }
};

// sum_j W_ij at a point of an unbounded cubic lattice of spacing s: 1/s^3 up
// to the kernel's lattice-sum error (+0.18% at h = 1.5 s). A solver that holds
// every particle at 1/s^3 would squeeze a lattice at rest that much, which is
// more than the 0.1% density error dfsph is asked for.
inline float lattice_number_density(const CubicSpline& k, float s) {
  const int n = static_cast<int>(std::ceil(k.support / s));
  double sum = 0;
  for (int a = -n; a <= n; ++a) {
    for (int b = -n; b <= n; ++b) {
      for (int c = -n; c <= n; ++c) {
        sum += k.w(s * std::sqrt(static_cast<float>(a * a + b * b + c * c)));
      }
    }
  }
  return static_cast<float>(sum);
}

}  // namespace wisp
