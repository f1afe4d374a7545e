#include "viscon/surfaces/feature_curve.h"

#include <gtest/gtest.h>

#include <numbers>

namespace viscon {
namespace {

TEST(FeatureCurve, ForwardsToTheHeldCurve) {
  const SegmentFeature s(Vec3(0, 0, 0), Vec3(1, 0, 0));
  const FeatureCurve fs = s;
  EXPECT_EQ(fs.kind(), FeatureCurve::Kind::kSegment);
  ASSERT_NE(fs.segment(), nullptr);
  EXPECT_EQ(fs.polyline(), nullptr);
  EXPECT_TRUE(fs.point(0.5).isApprox(s.point(0.5)));
  EXPECT_EQ(fs.describe(), s.describe());

  const FeatureCurve fp = PolylineFeature({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)});
  EXPECT_EQ(fp.kind(), FeatureCurve::Kind::kPolyline);
  EXPECT_EQ(fp.tauMax(), 2.0);
  EXPECT_TRUE(fp.derivative(1.5).isApprox(Vec3(0, 1, 0)));

  const EllipseArcFeature e =
      EllipseArcFeature::circleArc(Vec3::Zero(), Vec3::UnitZ(), 1.0, 0.5, 2.0);
  const FeatureCurve fe = e;
  EXPECT_EQ(fe.kind(), FeatureCurve::Kind::kEllipseArc);
  EXPECT_EQ(fe.tauMin(), 0.5);
  EXPECT_EQ(fe.tauMax(), 2.0);
  EXPECT_TRUE(fe.point(1.0).isApprox(e.point(1.0)));
  EXPECT_TRUE(fe.derivative(1.0).isApprox(e.derivative(1.0)));
  ASSERT_NE(fe.ellipseArc(), nullptr);
}

}  // namespace
}  // namespace viscon
