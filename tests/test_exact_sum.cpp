// core/exact_sum.h: the dfsph solves' mean error and the stats' sums are the same bits in any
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

// WideSum: stats.jsonl's sums, of either sign.

using wisp::WideSum;

namespace {

std::vector<double> signed_spread(std::size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> exponent(-40.0, 40.0), mantissa(1.0, 2.0);
  std::bernoulli_distribution negative(0.5);
  std::vector<double> v(n);
  for (double& x : v) x = std::ldexp(mantissa(rng), static_cast<int>(exponent(rng))) * (negative(rng) ? -1 : 1);
  return v;
}

}  // namespace

TEST(WideSum, IsTheSameBitsInAnyOrderAndOverPiecesJoinedByLimbs) {
  std::vector<double> v = signed_spread(30000, 11);
  WideSum forward;
  for (double x : v) forward.add(x);
  double f1 = 0, f2 = 0;
  for (double x : v) f1 += x;
  std::vector<double> r(v.rbegin(), v.rend());
  for (double x : r) f2 += x;
  ASSERT_NE(f1, f2);  // a floating sum's order shows
  WideSum backward;
  for (double x : r) backward.add(x);
  EXPECT_EQ(forward, backward);
  // Three uneven pieces, added limb by limb as processes' sums are.
  std::shuffle(v.begin(), v.end(), std::mt19937(5));
  WideSum pieces[3];
  for (std::size_t i = 0; i < v.size(); ++i) pieces[i < 10 ? 0 : (i < 20000 ? 1 : 2)].add(v[i]);
  uint64_t words[WideSum::kLimbs] = {};
  for (const WideSum& p : pieces) {
    uint64_t l[WideSum::kLimbs];
    p.to_limbs(l);
    for (int k = 0; k < WideSum::kLimbs; ++k) words[k] += l[k];
  }
  EXPECT_EQ(WideSum::from_limbs(words), forward);
  // And near the exact sum: terms below 2^-40 are far inside the fixed point.
  long double exact = 0;
  std::sort(v.begin(), v.end(), [](double a, double b) { return std::fabs(a) < std::fabs(b); });
  for (double x : v) exact += x;
  EXPECT_NEAR(forward.value(), static_cast<double>(exact), 1e-12 * std::fabs(static_cast<double>(exact)));
}

TEST(WideSum, CarriesBothSignsExactlyWhereADoubleLosesThem) {
  WideSum s;
  s.add(1e20);
  s.add(1.0);
  s.add(-1e20);
  EXPECT_EQ(s.value(), 1.0);  // a double sum gives 0
  WideSum t;
  t.add(-1.5);
  t.add(0.25);
  EXPECT_EQ(t.value(), -1.25);
  WideSum zero;
  for (double x : signed_spread(1000, 3)) {
    zero.add(x);
    zero.add(-x);
  }
  EXPECT_EQ(zero, WideSum{});
  EXPECT_EQ(zero.value(), 0.0);
  // The smallest a term keeps: 2^-128.
  WideSum tiny;
  tiny.add(std::ldexp(1.0, -128));
  tiny.add(std::ldexp(1.0, -140));  // below it: nothing
  EXPECT_EQ(tiny.value(), std::ldexp(1.0, -128));
}

TEST(WideSum, HoldsTermsPastItsRangeToItsLimitAndSkipsNaN) {
  WideSum s;
  s.add(std::nan(""));
  EXPECT_EQ(s.value(), 0.0);
  s.add(1e300);
  const double top = std::ldexp(1.0, WideSum::kTop);
  EXPECT_GT(s.value(), 0.99 * top);  // a blown-up term shows as huge, not as a wrap to negative
  EXPECT_LT(s.value(), top);
  for (int k = 0; k < 1000; ++k) s.add(1e300);
  EXPECT_GT(s.value(), 999 * top);
  WideSum n;
  n.add(-1e300);
  EXPECT_LT(n.value(), -0.99 * top);
}
