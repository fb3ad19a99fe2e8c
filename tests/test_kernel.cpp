// The cubic spline kernel: normalisation, derivative, Laplacian, support.
#include <gtest/gtest.h>

#include <cmath>

#include "core/kernel.h"

namespace wisp {
namespace {

constexpr double pi = 3.14159265358979323846;

// Integral over space of a radial function f(r) on [0, 2h], Simpson's rule in double.
template <class F>
double radial_integral(F f, double h, int n = 20000) {
  const double b = 2 * h, dr = b / n;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double r = k * dr;
    const double wgt = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    sum += wgt * 4 * pi * r * r * f(r);
  }
  return sum * dr / 3;
}

class KernelTest : public ::testing::TestWithParam<float> {};

TEST_P(KernelTest, IntegratesToOne) {
  const CubicSpline k(GetParam());
  EXPECT_NEAR(radial_integral([&](double r) { return k.w(static_cast<float>(r)); }, k.h), 1.0, 1e-3);
}

TEST_P(KernelTest, GradientIsTheDerivative) {
  const CubicSpline k(GetParam());
  const float h = k.h;
  for (int i = 1; i < 200; ++i) {
    const float r = 2.0f * h * static_cast<float>(i) / 200.0f;
    if (std::abs(r - h) < 1e-3f * h) continue;  // the second derivative jumps at q = 1
    const double e = 1e-3 * h;
    const double fd = (k.w(static_cast<float>(r + e)) - k.w(static_cast<float>(r - e))) / (2 * e);
    const double scale = std::abs(k.dw_dr(0.5f * h)) + 1e-30;
    EXPECT_NEAR(k.dw_dr(r), fd, 2e-3 * scale) << "r/h = " << r / h;
    // grad_factor is dW/dr / r, so that grad W(d) = d * grad_factor(|d|).
    EXPECT_NEAR(k.grad_factor(r) * r, k.dw_dr(r), 1e-5 * scale) << "r/h = " << r / h;
  }
}

TEST_P(KernelTest, LaplacianIntegratesToZeroAndMatchesFiniteDifferences) {
  const CubicSpline k(GetParam());
  const double h = k.h;
  const double integral = radial_integral([&](double r) { return r > 0 ? k.laplacian(static_cast<float>(r)) : 0.0; }, h);
  const double magnitude = radial_integral([&](double r) { return r > 0 ? std::abs(k.laplacian(static_cast<float>(r))) : 0.0; }, h);
  EXPECT_LT(std::abs(integral), 1e-3 * magnitude);

  // The 3D Laplacian of a radial function is W'' + (2/r) W'.
  auto w = [&](double r) { return static_cast<double>(k.w(static_cast<float>(r))); };
  for (int i = 1; i < 100; ++i) {
    const double r = 2.0 * h * i / 100.0;
    if (std::abs(r - h) < 0.03 * h) continue;
    const double e = 1e-2 * h;
    const double d1 = (w(r + e) - w(r - e)) / (2 * e);
    const double d2 = (w(r + e) - 2 * w(r) + w(r - e)) / (e * e);
    const double fd = d2 + 2.0 / r * d1;
    const double scale = std::abs(k.laplacian(0.0f));
    EXPECT_NEAR(k.laplacian(static_cast<float>(r)), fd, 1e-2 * scale) << "r/h = " << r / h;
  }
}

TEST_P(KernelTest, VanishesAtAndBeyondTheSupport) {
  const CubicSpline k(GetParam());
  for (float q : {2.0f, 2.0001f, 2.5f, 10.0f}) {
    EXPECT_EQ(k.w(q * k.h), 0.0f) << q;
    EXPECT_EQ(k.dw_dr(q * k.h), 0.0f) << q;
    EXPECT_EQ(k.grad_factor(q * k.h), 0.0f) << q;
    EXPECT_EQ(k.laplacian(q * k.h), 0.0f) << q;
  }
  EXPECT_GT(k.w(1.999f * k.h), 0.0f);
  EXPECT_FLOAT_EQ(k.support, 2.0f * k.h);
}

INSTANTIATE_TEST_SUITE_P(SmoothingLengths, KernelTest, ::testing::Values(0.01f, 0.03f, 1.0f));

// Why the original write-up's Laplacian is not used: its integral is not zero,
// so it would create or destroy momentum and heat in a uniform field.
TEST(KernelOriginalLaplacian, DoesNotIntegrateToZero) {
  const double h = 0.03;
  auto original = [&](double r) {
    const double q = r / h, s = 1.0 / (pi * std::pow(h, 5));
    return q < 1 ? s * (3 * q - 6) : (q < 2 ? s * -3 * (2 - q) : 0.0);
  };
  const double integral = radial_integral(original, h);
  const double magnitude = radial_integral([&](double r) { return std::abs(original(r)); }, h);
  EXPECT_GT(std::abs(integral), 0.5 * magnitude);
}

}  // namespace
}  // namespace wisp
