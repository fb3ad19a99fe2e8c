#pragma once
// What a solid wall adds to a particle's SPH sums: the neighbours the wall
// stands in for, as if the particles' lattice went on behind it (a density
// map, Koschier & Bender 2017, for a locally flat wall). A particle at
// distance d from the wall would have layers of neighbours, one spacing s
// apart, at distances z_k = d + s/2 + k s beyond it, each a plane of
// particles of areal density 1/s^2:
//   number density += n0 Phi(d),  Phi(d) = s sum_k A(z_k),  n0 = 1/s^3,
//   A(z) = integral of W over the plane at distance z.
// Summing the layers, rather than integrating W over the half-space, is what
// keeps a lattice at rest against a wall at its rest density: the integral
// is off by the midpoint rule's error (1.5% at the first layer for h = 1.5 s);
// the layer sum matches the lattice's own sum to 0.1%.
//
// Where walls meet (an edge, a corner), the fluid's share of the kernel is
// the product of each wall's, 1 - Phi_total = prod (1 - Phi_c): exact for
// overlapping layers of a separable kernel, within 0.3% of the lattice's sum
// at a corner for this one. Adding the walls' Phi instead counts the corner
// twice (+9% at an edge).

#include <array>
#include <cmath>

#include "core/kernel.h"

namespace wisp {

class BoundaryKernel {
 public:
  BoundaryKernel() = default;
  BoundaryKernel(const CubicSpline& k, float spacing)
      : lo_(-k.support), hi_(k.support), inv_step_(kSamples / (2.0f * k.support)) {
    const double step = (hi_ - lo_) / kSamples;
    for (int i = 0; i <= kSamples; ++i) phi_[i] = static_cast<float>(layer_sum(k, spacing, lo_ + i * step));
    for (int i = 0; i <= kSamples; ++i) {
      const int a = i > 0 ? i - 1 : i, b = i < kSamples ? i + 1 : i;
      slope_[i] = static_cast<float>((phi_[a] - phi_[b]) / ((b - a) * step));
    }
  }

  // The wall's share of the kernel at signed distance d (negative: past the
  // surface; at -2h and beyond, the whole kernel, 1 to the lattice's 0.2%).
  float phi(float d) const { return lookup(phi_, d); }
  // -dPhi/dd, 1/m: how fast it grows toward the wall.
  float slope(float d) const { return lookup(slope_, d); }
  // Beyond this distance a wall adds nothing.
  float reach() const { return hi_; }

 private:
  static constexpr int kSamples = 512;

  // A(z) = 2 pi int_|z|^2h W(r) r dr (a plane point at radius rho from the
  // foot is at r^2 = z^2 + rho^2), by Simpson's rule.
  static double plane_integral(const CubicSpline& k, double z) {
    constexpr int kSteps = 256;
    z = std::abs(z);
    const double hi = k.support;
    if (z >= hi) return 0;
    const double h = (hi - z) / kSteps;
    double sum = 0;
    for (int i = 0; i <= kSteps; ++i) {
      const double r = z + i * h;
      sum += k.w(static_cast<float>(r)) * r * (i == 0 || i == kSteps ? 1 : (i % 2 ? 4 : 2));
    }
    return 2.0 * 3.14159265358979323846 * sum * h / 3.0;
  }

  static double layer_sum(const CubicSpline& k, double s, double d) {
    double sum = 0;
    for (int layer = 0;; ++layer) {
      const double z = d + (0.5 + layer) * s;
      if (z >= k.support) break;
      sum += plane_integral(k, z);
    }
    return s * sum;
  }

  // Linear in d; held at the nearest end outside the table (0 beyond reach).
  float lookup(const std::array<float, kSamples + 1>& t, float d) const {
    if (!(d < hi_)) return 0.0f;
    const float u = std::max(d - lo_, 0.0f) * inv_step_;
    const int i = std::min(static_cast<int>(u), kSamples - 1);
    const float f = std::min(u - static_cast<float>(i), 1.0f);
    return t[i] + (t[i + 1] - t[i]) * f;
  }

  float lo_ = 0, hi_ = 0, inv_step_ = 0;
  std::array<float, kSamples + 1> phi_{}, slope_{};
};

}  // namespace wisp
