// The domain's walls in air mode (physics/lattice_walls.h): a lattice at rest
// in a box sees, at every point, its own unbounded number density, and the
// walls' gradient is the derivative of what they add.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/kernel.h"
#include "core/rng.h"
#include "physics/lattice_walls.h"

namespace wisp {
namespace {

// The walls of the box [0, L]^3 near x, as boundary.cpp finds them.
int walls_near(const LatticeWalls& lw, const float x[3], float L, LatticeWalls::Wall* out) {
  int count = 0;
  for (int a = 0; a < 3; ++a) {
    if (x[a] < lw.reach()) out[count++] = {a, x[a], 1.0f};
    if (L - x[a] < lw.reach()) out[count++] = {a, L - x[a], -1.0f};
  }
  return count;
}

class LatticeWallsTest : public ::testing::TestWithParam<float> {};

// Every point of a box of n^3 lattice points (the first half a spacing in
// from each wall, as the air fill puts them), from one point across, where
// both walls of each axis reach every point, to seven: the neighbours inside
// the box plus what the walls add are the unbounded lattice's number
// density. The walls' plane integrals with their product where walls meet
// (boundary_density.h) are off by up to 0.2% at the corners.
TEST_P(LatticeWallsTest, ALatticeInABoxHasTheUnboundedLatticesDensityEverywhere) {
  const float s = 0.02f, ratio = GetParam();
  const CubicSpline k(ratio * s);
  const LatticeWalls lw(k, s);
  const double n0 = lattice_number_density(k, s);
  const auto at = [s](int m) { return (static_cast<float>(m) + 0.5f) * s; };
  for (const int n : {1, 2, 3, 7}) {
    const float L = static_cast<float>(n) * s;
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        for (int l = 0; l < n; ++l) {
          const float x[3] = {at(i), at(j), at(l)};
          double inside = 0;
          for (int p = 0; p < n; ++p)
            for (int q = 0; q < n; ++q)
              for (int r = 0; r < n; ++r) {
                const double dx = (p - i) * static_cast<double>(s), dy = (q - j) * static_cast<double>(s),
                             dz = (r - l) * static_cast<double>(s);
                inside += k.w(static_cast<float>(std::sqrt(dx * dx + dy * dy + dz * dz)));
              }
          LatticeWalls::Wall near[6];
          const int count = walls_near(lw, x, L, near);
          const double total = inside + lw.share(near, count).density;
          worst = std::max(worst, std::abs(total / n0 - 1.0));
        }
      }
    }
    std::printf("ratio %.1f, %d^3 points: largest relative error %.2e\n", ratio, n, worst);
    EXPECT_LT(worst, 1e-5) << n << "^3 points";
  }
}

// Anywhere in the box, a particle off the lattice included: the gradient the
// walls report is the central difference of the density they add, to the
// difference's own error. (With the sums' derivative interpolated apart from
// the density, the two differed by 4-8 % of the largest gradient between
// samples, enough to stir still air.)
TEST_P(LatticeWallsTest, TheGradientIsTheDerivativeOfTheDensity) {
  const float s = 0.02f, ratio = GetParam();
  const CubicSpline k(ratio * s);
  const LatticeWalls lw(k, s);
  Pcg32 rng(7, 1);
  double largest = 0, worst = 0;
  for (int t = 0; t < 2000; ++t) {
    // Boxes 3 and 7 spacings across: in the first, both walls of an axis
    // reach most points.
    const float L = (t % 2 ? 3.0f : 7.0f) * s;
    float x[3];
    for (float& c : x) c = 0.1f * s + rng.uniform() * (L - 0.2f * s);
    LatticeWalls::Wall near[6];
    const LatticeWalls::Share at = lw.share(near, walls_near(lw, x, L, near));
    for (int a = 0; a < 3; ++a) {
      const float e = 1e-3f * s;
      float hi[3] = {x[0], x[1], x[2]}, lo[3] = {x[0], x[1], x[2]};
      hi[a] += e;
      lo[a] -= e;
      const double dh = lw.share(near, walls_near(lw, hi, L, near)).density;
      const double dl = lw.share(near, walls_near(lw, lo, L, near)).density;
      const double fd = (dh - dl) / (2.0 * static_cast<double>(e));
      largest = std::max(largest, std::abs(fd));
      worst = std::max(worst, std::abs(fd - at.gradient[static_cast<std::size_t>(a)]));
    }
  }
  EXPECT_LT(worst, 1e-3 * largest);
}

INSTANTIATE_TEST_SUITE_P(SmoothingRatios, LatticeWallsTest, ::testing::Values(1.0f, 1.3f, 1.5f, 2.0f));

}  // namespace
}  // namespace wisp
