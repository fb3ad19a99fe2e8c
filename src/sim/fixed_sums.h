#pragma once
// Fixed-point sums for air mode's coarse level (sim/coarse_level.cpp),
// whose operator and right-hand side every process of a spread run must
// hold alike.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/exact_sum.h"
#include "sim/partition.h"

namespace wisp {

__extension__ typedef __int128 Int128;

// Sums of doubles of either sign as whole multiples of a unit every process
// agrees on: 2^-62 of the largest term anywhere, so that each term is a
// 63-bit integer and a sum of up to 2^64 of them fits in 128 bits. Integer
// addition is exact, so the sums are the same bits in any order or grouping.
class FixedSums {
 public:
  // `most`: the largest magnitude of any term, over every process.
  void reset(std::size_t count, double most) {
    acc_.assign(count, 0);
    int e = 0;
    std::frexp(most > 0 && std::isfinite(most) ? most : 1.0, &e);
    unit_ = std::ldexp(1.0, e - 62);
    inv_unit_ = std::ldexp(1.0, 62 - e);
  }
  void add(std::size_t k, double v) {
    const double q = v * inv_unit_;
    if (!(q == q)) return;  // NaN: nothing (the integrate stage reports a blown-up state)
    acc_[k] += static_cast<Int128>(std::llround(std::fmax(-0x1p62, std::fmin(q, 0x1p62))));
  }
  // Adds another's sums of the same count and `most` (a thread's part).
  void add(const FixedSums& other) {
    for (std::size_t k = 0; k < acc_.size(); ++k) acc_[k] += other.acc_[k];
  }
  // Every process's sums added together, the same on all.
  void join(Partition* part) {
    if (part == nullptr) return;
    words_.resize(acc_.size() * 4);
    for (std::size_t k = 0; k < acc_.size(); ++k) {
      const auto u = static_cast<Uint128>(acc_[k]);
      for (int l = 0; l < 4; ++l) words_[4 * k + l] = static_cast<uint64_t>(u >> (32 * l)) & 0xffffffffu;
    }
    part->sum(words_.data(), static_cast<int>(words_.size()));
    for (std::size_t k = 0; k < acc_.size(); ++k) {
      Uint128 u = 0, carry = 0;
      for (int l = 0; l < 4; ++l) {
        const Uint128 v = static_cast<Uint128>(words_[4 * k + l]) + carry;
        u |= (v & 0xffffffffu) << (32 * l);
        carry = v >> 32;
      }
      acc_[k] = static_cast<Int128>(u);  // modulo 2^128, as the two's complement sum is
    }
  }
  double value(std::size_t k) const { return static_cast<double>(acc_[k]) * unit_; }
  std::size_t memory_bytes() const { return acc_.capacity() * sizeof(Int128) + words_.capacity() * sizeof(uint64_t); }

 private:
  std::vector<Int128> acc_;
  std::vector<uint64_t> words_;
  double unit_ = 1, inv_unit_ = 1;
};

}  // namespace wisp
