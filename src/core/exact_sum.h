#pragma once
// A sum of non-negative floats in fixed point, exact to 2^-64: integer
// addition is associative, so the sum is the same bits whatever order and
// grouping its terms are added in, over threads or over processes
// (sim/partition.h), where a floating sum changes with its grouping. The
// dfsph solves stop on a mean error, and each process of a spread run must
// stop after the same correction one process would.

#include <cstdint>

namespace wisp {

// GCC's 128-bit integer, an extension of the language.
__extension__ typedef unsigned __int128 Uint128;

class ExactSum {
 public:
  // Terms are held to [0, kMost]: a relative error beyond it is a blown-up
  // state, which the integrate stage reports. NaN counts as kMost.
  static constexpr float kMost = 1048576.0f;  // 2^20
  // What sum_limbs exchanges: 4 limbs of 32 bits, each in a 64-bit word,
  // so that words added over up to 2^32 processes do not overflow.
  static constexpr int kLimbs = 4;

  void add(float v) {
    if (!(v >= 0.0f)) {
      if (v == v) return;  // negative: nothing
      v = kMost;
    }
    if (v > kMost) v = kMost;
    const auto d = static_cast<double>(v);
    const auto whole = static_cast<uint64_t>(d);
    // d - whole is exact, and so is its scaling by a power of two.
    const auto part = static_cast<uint64_t>((d - static_cast<double>(whole)) * 18446744073709551616.0);
    acc_ += (static_cast<Uint128>(whole) << 64) + part;
  }
  void add(const ExactSum& o) { acc_ += o.acc_; }

  double value() const {
    return static_cast<double>(static_cast<uint64_t>(acc_ >> 64)) +
           static_cast<double>(static_cast<uint64_t>(acc_)) * 0x1p-64;
  }

  void to_limbs(uint64_t out[kLimbs]) const {
    for (int k = 0; k < kLimbs; ++k) out[k] = static_cast<uint64_t>(acc_ >> (32 * k)) & 0xffffffffu;
  }
  static ExactSum from_limbs(const uint64_t in[kLimbs]) {
    ExactSum s;
    for (int k = 0; k < kLimbs; ++k) s.acc_ += static_cast<Uint128>(in[k]) << (32 * k);
    return s;
  }

  bool operator==(const ExactSum&) const = default;

 private:
  Uint128 acc_ = 0;
};

}  // namespace wisp
