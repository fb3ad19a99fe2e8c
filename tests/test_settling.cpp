// Settling of aerosol through still air: the settling law against Hinds's
// tabulated values and the properties of air at other temperatures and
// pressures, and lone particles that fall at that speed wherever they are.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "wisp/settling.h"
#include "validation/experiments.h"

namespace wisp {
namespace {

constexpr double kG = 9.81;

// Unit-density spheres in air at 20 C and 1 atm: settling speeds tabulated by
// Hinds (1999), Aerosol Technology, Appendix A11 (speeds beyond Re ~ 1 with
// the corrected drag). Tolerance 3%: the slip correction's constants differ
// between authors by up to 1.5% at 0.1 um.
TEST(Settling, MatchesHindsAtOneAtmosphere) {
  struct Row { double d, v; };
  const Row table[] = {{0.1e-6, 8.6e-7}, {1e-6, 3.5e-5}, {10e-6, 3.06e-3}, {100e-6, 0.25}};
  const AirProperties air = air_at(293.15, 101325);
  for (const Row& r : table) {
    const double v = settling_speed(r.d, 1000, kG, air);
    std::printf("d = %g um: %.4g m/s, Hinds %.4g m/s (%+.2f%%)\n", r.d * 1e6, v, r.v, 100 * (v / r.v - 1));
    EXPECT_NEAR(v, r.v, 0.03 * r.v) << "d = " << r.d;
  }
}

// The gas's properties against tables: the viscosity of air at 400 K,
// 2.301e-5 Pa s (Incropera & DeWitt, Table A.4), and its mean free path,
// which kinetic theory scales as 1/p at one temperature (Hinds eq. 2.27):
// 66 nm at 1 atm, 0.2675 um at 25 kPa.
TEST(Settling, AirPropertiesFollowTemperatureAndPressure) {
  EXPECT_NEAR(air_viscosity(293.15), 1.81e-5, 0.01 * 1.81e-5);
  EXPECT_NEAR(air_viscosity(400), 2.301e-5, 0.01 * 2.301e-5);
  EXPECT_NEAR(air_mean_free_path(293.15, 101325), 66e-9, 1e-3 * 66e-9);
  EXPECT_NEAR(air_mean_free_path(293.15, 25000), 66e-9 * 101325 / 25000, 1e-3 * 66e-9 * 101325 / 25000);
}

// At 25 kPa and at 400 K, against Stokes-Cunningham speeds built from the
// tabulated gas (the viscosity above; the mean free path of Hinds eq. 2.28)
// rather than from the code's own functions. Tolerance 3%.
TEST(Settling, FollowsTheGasAtLowPressureAndHighTemperature) {
  struct Gas { double T, p, mu; };
  const Gas gases[] = {{293.15, 25000, 1.81e-5}, {400, 101325, 2.301e-5}};
  for (const Gas& g : gases) {
    const double rho_a = g.p * 0.028965 / (8.314462618 * g.T);
    const double lambda = 66e-9 * (101325 / g.p) * (g.T / 293.15) * (1 + 110 / 293.15) / (1 + 110 / g.T);
    for (double d : {0.3e-6, 1e-6, 10e-6}) {
      const double kn = 2 * lambda / d;
      const double cc = 1 + kn * (1.257 + 0.4 * std::exp(-1.1 / kn));
      const double expected = (1000 - rho_a) * kG * d * d * cc / (18 * g.mu);
      const double v = settling_speed(d, 1000, kG, air_at(g.T, g.p));
      std::printf("%g K, %g Pa, d = %g um: %.4g m/s, expected %.4g m/s (%+.2f%%)\n", g.T, g.p, d * 1e6, v, expected,
                  100 * (v / expected - 1));
      EXPECT_NEAR(v, expected, 0.03 * expected) << g.T << " K, " << g.p << " Pa, d = " << d;
    }
  }
  // What the fixed 293 K, 1 atm gas got wrong: at 25 kPa a 1 um drop falls
  // faster (more slip), at 400 K slower (more viscous).
  const double ref = settling_speed(1e-6, 1000, kG, air_at(293.15, 101325));
  EXPECT_GT(settling_speed(1e-6, 1000, kG, air_at(293.15, 25000)), 1.3 * ref);
  EXPECT_LT(settling_speed(10e-6, 1000, kG, air_at(400, 101325)), 0.85 * settling_speed(10e-6, 1000, kG, air_at(293.15, 101325)));
}

// No jump where the drag law used to change at Re = 1 (a 15% drop): the
// speed grows smoothly with the diameter through it.
TEST(Settling, SpeedIsContinuousAcrossReynoldsOne) {
  const AirProperties air = air_at(293.15, 101325);
  double prev = settling_speed(60e-6, 1000, kG, air);
  for (double d = 60.5e-6; d <= 120e-6; d += 0.5e-6) {
    const double v = settling_speed(d, 1000, kG, air);
    EXPECT_GT(v, prev) << "d = " << d;
    EXPECT_LT(v / prev, 1.02) << "d = " << d;
    prev = v;
  }
}

// The tabulated speed by temperature reads back the formula.
TEST(Settling, TableReadsTheFormula) {
  const SettlingTable table(1e-6, 1000, kG, 101325);
  for (float T : {250.0f, 293.15f, 400.5f, 873.0f}) {
    const double v = settling_speed(1e-6, 1000, kG, air_at(T, 101325));
    EXPECT_NEAR(table.at(T), v, 1e-4 * v) << T;
  }
}

// Lone drops in still air (validation::lone_drop_speeds) at heights from 0.1
// to 10 m and in a domain offset by 100 m: each falls at the Stokes-
// Cunningham speed within 2%, even where one step's fall is far below a
// float's spacing at that height (1e-7 m a step for 0.3 um drops at y = 110
// m, where floats are 7.6e-6 m apart). Before the rounding was carried, 0.3
// um drops stopped from 0.5 m up.
TEST(Settling, LoneParticlesFallAtTheirSpeedAtAnyHeight) {
  const std::vector<double> heights = {0.1, 0.3, 1, 3, 10};
  const AirProperties air = air_at(293.15, 101325);
  for (double offset : {0.0, 100.0}) {
    for (double d : {0.3e-6, 1e-6, 3e-6, 10e-6}) {
      const double kn = 2 * air.mean_free_path / d;
      const double stokes =
          (1000 - air.density) * kG * d * d * (1 + kn * (1.257 + 0.4 * std::exp(-1.1 / kn))) / (18 * 1.81e-5);
      const auto speeds = validation::lone_drop_speeds(d, 1000, 293.15, 101325, heights, offset, 5e-3);
      for (std::size_t k = 0; k < heights.size(); ++k) {
        EXPECT_NEAR(speeds[k] / stokes, 1.0, 0.02)
            << "d = " << d * 1e6 << " um at y = " << offset + heights[k] << " m: " << speeds[k] << " m/s against "
            << stokes << " m/s";
      }
    }
  }
}

}  // namespace
}  // namespace wisp
