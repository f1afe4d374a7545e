#include "viscon/viz/scale_bar.h"

#include <gtest/gtest.h>

#include <cmath>

#include "viscon/common/error.h"

namespace viscon {
namespace {

bool isRound(double x) {
  const double k = std::floor(std::log10(x) + 1e-12);
  const double m = x / std::pow(10.0, k);
  return std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9;
}

TEST(ScaleBar, PicksTheLargestRoundLengthInTheRange) {
  EXPECT_DOUBLE_EQ(roundScaleLength(2.0, 0.1, 0.25), 0.5);      // [0.2, 0.5]
  EXPECT_DOUBLE_EQ(roundScaleLength(1.0, 0.1, 0.25), 0.2);      // [0.1, 0.25]
  EXPECT_DOUBLE_EQ(roundScaleLength(7.0, 0.1, 0.25), 1.0);      // [0.7, 1.75]
  EXPECT_DOUBLE_EQ(roundScaleLength(30.0, 0.1, 0.25), 5.0);     // [3, 7.5]
  EXPECT_DOUBLE_EQ(roundScaleLength(0.013, 0.1, 0.25), 0.002);  // [1.3, 3.25] mm
  EXPECT_DOUBLE_EQ(roundScaleLength(4000.0, 0.1, 0.25), 1000.0);
}

TEST(ScaleBar, EveryWidthGetsARoundLengthWithinTheFractions) {
  for (double w = 1e-4; w < 1e5; w *= 1.137) {
    const double len = roundScaleLength(w, 0.1, 0.25);
    EXPECT_TRUE(isRound(len)) << w;
    EXPECT_GE(len, 0.1 * w * (1 - 1e-12)) << w;
    EXPECT_LE(len, 0.25 * w * (1 + 1e-12)) << w;
  }
}

TEST(ScaleBar, NarrowRangeFallsBackToTheNearestRoundNumber) {
  // [0.3, 0.4] holds no 1, 2, 5 x 10^k; its log-middle 0.346 is nearer 0.5 than 0.2 in log
  // scale (ratio 1.44 against 1.73); [0.21, 0.24] has its middle 0.224 next to 0.2.
  EXPECT_DOUBLE_EQ(roundScaleLength(1.0, 0.3, 0.4), 0.5);
  EXPECT_DOUBLE_EQ(roundScaleLength(1.0, 0.21, 0.24), 0.2);
}

TEST(ScaleBar, RejectsBadArguments) {
  EXPECT_THROW(roundScaleLength(0.0), InputError);
  EXPECT_THROW(roundScaleLength(1.0, 0.3, 0.2), InputError);
  EXPECT_THROW(roundScaleLength(1.0, 0.0, 0.2), InputError);
  EXPECT_THROW(roundScaleLength(std::nan("")), InputError);
}

TEST(ScaleBar, FormatsLengthsWithAReadableUnit) {
  EXPECT_EQ(formatLength(0.5), "0.5 m");
  EXPECT_EQ(formatLength(2.0), "2 m");
  EXPECT_EQ(formatLength(0.02), "20 mm");
  EXPECT_EQ(formatLength(5e-6), "5 \u00b5m");
  EXPECT_EQ(formatLength(2000.0), "2 km");
  EXPECT_THROW(formatLength(-1.0), InputError);
}

}  // namespace
}  // namespace viscon
