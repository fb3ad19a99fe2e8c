#pragma once
// Whole multiples of a unit, for sums that must come out the same bits
// however their terms are grouped: over threads, or over the processes of a
// spread run, each of which adds its own particles' terms (the pictures of
// render/). Float sums depend on their order; integer sums do not.

#include <cmath>
#include <cstdint>

namespace wisp {

class FixedUnit {
 public:
  FixedUnit() = default;
  // A unit of 2^-40 to 2^-39 of `most`, the largest term anywhere (a power
  // of two, so that scaling is exact): a sum of up to 2^22 such terms fits
  // in 63 bits.
  static FixedUnit below(double most) {
    int e = 0;
    std::frexp(most > 0 && std::isfinite(most) ? most : 1.0, &e);
    FixedUnit u;
    u.unit_ = std::ldexp(1.0, e - kBits);
    u.inv_ = std::ldexp(1.0, kBits - e);
    return u;
  }
  // v in units, not yet whole: a factor that terms are v times a weight of
  // at most 1 (a kernel's share). One beyond the largest is held at the
  // largest; NaN (a blown-up state) adds nothing.
  double scaled(float v) const {
    const double q = static_cast<double>(v) * inv_;
    return q == q ? std::fmax(-kMost, std::fmin(q, kMost)) : 0.0;
  }
  // A scaled term in whole units, toward zero.
  static int64_t whole(double q) { return static_cast<int64_t>(q); }
  double value(int64_t q) const { return static_cast<double>(q) * unit_; }

 private:
  static constexpr int kBits = 40;
  static constexpr double kMost = 0x1p41;
  double unit_ = 1, inv_ = 1;
};

}  // namespace wisp
