#pragma once
// A sum of non-negative floats in fixed point, exact to 2^-64: integer
// addition is associative, so the sum is the same bits whatever order and
// grouping its terms are added in, over threads or over processes
// (sim/partition.h), where a floating sum changes with its grouping. The
// dfsph solves stop on a mean error, and each process of a spread run must
// stop after the same correction one process would.

#include <algorithm>
#include <bit>
#include <cmath>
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

namespace wisp {

// A sum of doubles of either sign in 256-bit fixed point, two's complement,
// exact to 2^-128 per term (smaller parts are cut toward zero) for terms
// below 2^74 in magnitude: stats.jsonl's sums (io/stats.cpp), the same bits
// over any thread or process count.
class WideSum {
 public:
  static constexpr int kWords = 4;      // 64-bit words, the lowest first
  static constexpr int kLimbs = 8;      // 32-bit limbs of them, as sum_limbs exchanges
  static constexpr int kFraction = 128;  // bits below the point
  static constexpr int kTop = 96;        // terms are held below 2^kTop

  void add(double v) {
    // v = mant 2^(biased - 1075), read from its bits: frexp and ldexp cost
    // ten times the rest (stats sum some ten terms a particle).
    const auto bits = std::bit_cast<uint64_t>(v);
    const bool negative = (bits >> 63) != 0;
    const int biased = static_cast<int>((bits >> 52) & 0x7ff);
    if (biased == 0) return;  // zero, or far below the fixed point's last bit
    uint64_t mant = (bits & ((uint64_t{1} << 52) - 1)) | (uint64_t{1} << 52);
    if (biased == 0x7ff && mant != (uint64_t{1} << 52)) return;  // NaN adds nothing
    int at = biased - 1075 + kFraction;  // where the mantissa's lowest bit falls in the words
    if (biased - 1022 > kTop) {
      // Past the range (infinity too): the largest term it holds, so that a blow-up shows.
      mant = (uint64_t{1} << 53) - 1;
      at = kTop - 53 + kFraction;
    }
    if (at <= -53) return;
    const Uint128 shifted = at >= 0 ? static_cast<Uint128>(mant) << (at % 64) : static_cast<Uint128>(mant >> -at);
    const int word = at >= 0 ? at / 64 : 0;
    // Two words at most, then the carry (or the borrow) on up.
    const uint64_t piece[2] = {static_cast<uint64_t>(shifted), static_cast<uint64_t>(shifted >> 64)};
    bool carry = false;
    for (int k = word; k < kWords; ++k) {
      const uint64_t p = k - word < 2 ? piece[k - word] : 0;
      if (k - word >= 2 && !carry) break;
      uint64_t r = 0;
      bool c1 = negative ? __builtin_sub_overflow(w_[k], p, &r) : __builtin_add_overflow(w_[k], p, &r);
      bool c2 = negative ? __builtin_sub_overflow(r, uint64_t{carry}, &r) : __builtin_add_overflow(r, uint64_t{carry}, &r);
      w_[k] = r;
      carry = c1 || c2;
    }
  }
  void add(const WideSum& o) { add_words(o.w_); }

  double value() const {
    uint64_t mag[kWords];
    std::copy(w_, w_ + kWords, mag);
    const bool negative = (mag[kWords - 1] >> 63) != 0;
    if (negative) negate(mag);
    double v = 0;
    for (int k = kWords - 1; k >= 0; --k) v += std::ldexp(static_cast<double>(mag[k]), 64 * k - kFraction);
    return negative ? -v : v;
  }

  // 32 bits a limb, each in a 64-bit word: words added over up to 2^32
  // processes do not overflow, and from_limbs carries them back.
  void to_limbs(uint64_t out[kLimbs]) const {
    for (int k = 0; k < kLimbs; ++k) out[k] = (w_[k / 2] >> (32 * (k % 2))) & 0xffffffffu;
  }
  static WideSum from_limbs(const uint64_t in[kLimbs]) {
    WideSum s;
    uint64_t carry = 0;
    for (int k = 0; k < kLimbs; ++k) {
      const Uint128 v = static_cast<Uint128>(in[k]) + carry;
      s.w_[k / 2] |= (static_cast<uint64_t>(v) & 0xffffffffu) << (32 * (k % 2));
      carry = static_cast<uint64_t>(v >> 32);
    }
    return s;  // what carries past the top is dropped: the sum is modulo 2^256
  }

  bool operator==(const WideSum&) const = default;

 private:
  static void negate(uint64_t v[kWords]) {
    uint64_t carry = 1;
    for (int k = 0; k < kWords; ++k) {
      const Uint128 x = static_cast<Uint128>(~v[k]) + carry;
      v[k] = static_cast<uint64_t>(x);
      carry = static_cast<uint64_t>(x >> 64);
    }
  }
  void add_words(const uint64_t v[kWords]) {
    uint64_t carry = 0;
    for (int k = 0; k < kWords; ++k) {
      const Uint128 x = static_cast<Uint128>(w_[k]) + v[k] + carry;
      w_[k] = static_cast<uint64_t>(x);
      carry = static_cast<uint64_t>(x >> 64);
    }
  }

  uint64_t w_[kWords] = {};
};

}  // namespace wisp
