// core/exact_sum.h: the dfsph solves' mean error is the same bits in any
// order and grouping, and exact to 2^-64 per term.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/exact_sum.h"

using wisp::ExactSum;

namespace {

std::vector<float> spread_of_magnitudes(std::size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> exponent(-30.0f, 12.0f), mantissa(1.0f, 2.0f);
  std::vector<float> v(n);
  for (float& x : v) x = std::ldexp(mantissa(rng), static_cast<int>(exponent(rng)));
  return v;
}

}  // namespace

TEST(ExactSum, IsTheSameBitsInAnyOrderAndGrouping) {
  std::vector<float> v = spread_of_magnitudes(20000, 7);
  ExactSum forward;
  for (float x : v) forward.add(x);
  // A floating sum of the same terms changes with the order: the test would
  // not show anything if these did not.
  double f1 = 0, f2 = 0;
  for (float x : v) f1 += x;
  std::vector<float> r(v.rbegin(), v.rend());
  for (float x : r) f2 += x;
  ASSERT_NE(f1, f2);
  ExactSum backward;
  for (float x : r) backward.add(x);
  EXPECT_EQ(forward, backward);
  // Three uneven pieces, as three processes would hold them, joined through limbs.
  ExactSum pieces[3];
  std::shuffle(v.begin(), v.end(), std::mt19937(3));
  for (std::size_t i = 0; i < v.size(); ++i) pieces[i < 1000 ? 0 : (i < 15000 ? 1 : 2)].add(v[i]);
  uint64_t words[ExactSum::kLimbs] = {};
  for (const ExactSum& p : pieces) {
    uint64_t l[ExactSum::kLimbs];
    p.to_limbs(l);
    for (int k = 0; k < ExactSum::kLimbs; ++k) words[k] += l[k];
  }
  EXPECT_EQ(ExactSum::from_limbs(words), forward);
  EXPECT_EQ(ExactSum::from_limbs(words).value(), forward.value());
}

TEST(ExactSum, IsExactForTermsOnItsGrid) {
  // Terms that are whole multiples of 2^-64 add with no rounding at all:
  // 2^-64 + 2^20 + 2^-64 is representable only by the fixed point.
  ExactSum s;
  s.add(std::ldexp(1.0f, -64));
  s.add(std::ldexp(1.0f, 20));
  s.add(std::ldexp(1.0f, -64));
  ExactSum t;
  t.add(std::ldexp(1.0f, 20));
  EXPECT_NE(s, t);
  // And 10 000 copies of 0.1f make 10 000 times 0.1f, within one grid step a term.
  ExactSum tenth;
  for (int i = 0; i < 10000; ++i) tenth.add(0.1f);
  EXPECT_NEAR(tenth.value(), 10000.0 * static_cast<double>(0.1f), 1e-12);
}

TEST(ExactSum, HoldsBlownUpTermsToItsLimit) {
  ExactSum s;
  s.add(std::nanf(""));
  s.add(1e30f);
  s.add(-5.0f);  // errors are never negative: nothing
  EXPECT_EQ(s.value(), 2.0 * static_cast<double>(ExactSum::kMost));
}
