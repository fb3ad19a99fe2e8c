// The gas model against reference tables: water's saturation vapour
// pressure (IAPWS-95).
#include <gtest/gtest.h>

#include <cstdio>

#include "wisp/gas.h"

namespace wisp {
namespace {

// IAPWS-95 saturation pressures (Wagner & Pruss 2002, Table 13.1; 0 C from
// the IAPWS-95 equation extrapolated 0.01 K below the triple point).
// Tolerance 0.1%, the requirement and three times the auxiliary
// equation's stated deviation from IAPWS-95.
TEST(Gas, WaterSaturationPressureMatchesIapws95) {
  struct Row { double celsius, pascal; };
  const Row table[] = {{0.0, 611.213}, {0.01, 611.655}, {20.0, 2339.2}, {50.0, 12352.0},
                       {100.0, 101418.0}, {150.0, 476160.0}};
  for (const Row& r : table) {
    const double p = water_saturation_pressure(static_cast<float>(r.celsius + 273.15));
    std::printf("%6.2f C: %.6g Pa, IAPWS-95 %.6g Pa (%+.3f%%)\n", r.celsius, p, r.pascal, 100 * (p / r.pascal - 1));
    EXPECT_NEAR(p, r.pascal, 1e-3 * r.pascal) << r.celsius << " C";
  }
}

// Below freezing, over supercooled water, the pressure keeps falling smoothly
// through the triple point and stays above the value over ice (it is over
// liquid): Murphy & Koop (2005) give 18.9 Pa at -40 C over liquid, 12.8 over ice.
TEST(Gas, WaterSaturationPressureIsContinuousBelowFreezing) {
  // 2e-4 K apart the pressure changes by 1.5e-5 of itself (7% per K).
  const double below = water_saturation_pressure(273.1599f), above = water_saturation_pressure(273.1601f);
  EXPECT_NEAR(below, above, 1e-4 * above);
  const double cold = water_saturation_pressure(233.15f);
  EXPECT_GT(cold, 15.0);
  EXPECT_LT(cold, 20.0);
}

}  // namespace
}  // namespace wisp
