#include "viscon/surfaces/polyline_feature.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

PolylineFeature lShape() {
  return PolylineFeature({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 2, 0)});
}

TEST(PolylineFeature, ParameterRunsOverPieces) {
  const PolylineFeature p = lShape();
  EXPECT_EQ(p.pieceCount(), 2);
  EXPECT_EQ(p.tauMax(), 2.0);
  EXPECT_TRUE(p.point(0.5).isApprox(Vec3(0.5, 0, 0)));
  EXPECT_TRUE(p.point(1.0).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(p.point(1.5).isApprox(Vec3(1, 1, 0)));
  EXPECT_TRUE(p.point(2.0).isApprox(Vec3(1, 2, 0)));
  // Right derivative at the interior vertex, last piece's at the end.
  EXPECT_TRUE(p.derivative(1.0).isApprox(Vec3(0, 2, 0)));
  EXPECT_TRUE(p.derivative(2.0).isApprox(Vec3(0, 2, 0)));
  EXPECT_TRUE(p.derivative(0.2).isApprox(Vec3(1, 0, 0)));
  EXPECT_EQ(p.pieceIndex(-3.0), 0);
  EXPECT_EQ(p.pieceIndex(7.0), 1);
  // Extension beyond the ends follows the end pieces.
  EXPECT_TRUE(p.point(-1.0).isApprox(Vec3(-1, 0, 0)));
  EXPECT_TRUE(p.point(2.5).isApprox(Vec3(1, 3, 0)));
  const SegmentFeature piece = p.piece(1);
  EXPECT_TRUE(piece.point(0.25).isApprox(p.point(1.25)));
}

TEST(PolylineFeature, DerivativeMatchesFiniteDifferences) {
  const PolylineFeature p = lShape();
  const double h = 1e-7;
  for (double tau : {0.3, 0.7, 1.2, 1.9}) {
    const Vec3 fd = (p.point(tau + h) - p.point(tau - h)) / (2 * h);
    EXPECT_NEAR((fd - p.derivative(tau)).norm(), 0.0, 1e-6) << tau;
  }
}

TEST(PolylineFeature, TooFewPointsIsInputError) {
  try {
    PolylineFeature({Vec3(0, 0, 0)});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("at least 2 points"));
  }
}

TEST(PolylineFeature, RepeatedPointsIsInputError) {
  try {
    PolylineFeature({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("repeated consecutive points 1 and 2"));
  }
  // Non-consecutive repeats are allowed (a closed outline).
  EXPECT_NO_THROW(PolylineFeature({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 0)}));
}

}  // namespace
}  // namespace viscon
