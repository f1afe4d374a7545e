#include "viscon/surfaces/ellipse_arc_feature.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

TEST(EllipseArcFeature, EvaluatesParametricEllipse) {
  const EllipseArcFeature e(Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 0, 0.5), 0.0, kPi);
  EXPECT_TRUE(e.point(0).isApprox(Vec3(3, 0, 0)));
  EXPECT_NEAR((e.point(kPi / 2) - Vec3(1, 0, 0.5)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(e.normal().isApprox(Vec3(0, -1, 0)));
  EXPECT_FALSE(e.closed());
  const double h = 1e-6;
  for (double tau : {0.1, 1.0, 2.5}) {
    const Vec3 fd = (e.point(tau + h) - e.point(tau - h)) / (2 * h);
    EXPECT_NEAR((fd - e.derivative(tau)).norm(), 0.0, 1e-9);
  }
}

TEST(EllipseArcFeature, CircleArcLiesOnTheCircle) {
  const Vec3 o(0.2, -0.1, 0.4), n(1, 2, -0.5);
  const EllipseArcFeature c = EllipseArcFeature::circleArc(o, n, 0.03, 0.0, 2 * kPi);
  EXPECT_TRUE(c.closed());
  for (int i = 0; i < 16; ++i) {
    const Vec3 p = c.point(i * 0.4);
    EXPECT_NEAR((p - o).norm(), 0.03, 1e-15);
    EXPECT_NEAR((p - o).dot(n.normalized()), 0.0, 1e-15);
  }
  // Counter-clockwise about the normal.
  EXPECT_GT((c.point(0) - o).cross(c.derivative(0)).dot(n), 0.0);
  // A reference direction fixes tau = 0.
  const EllipseArcFeature r =
      EllipseArcFeature::circleArc(Vec3::Zero(), Vec3::UnitZ(), 2.0, 0, 1, Vec3(1, 1, 5));
  EXPECT_TRUE(r.point(0).isApprox(Vec3(std::sqrt(2.0), std::sqrt(2.0), 0)));
}

TEST(EllipseArcFeature, ZeroRadiusIsInputError) {
  try {
    EllipseArcFeature::circleArc(Vec3::Zero(), Vec3::UnitZ(), 0.0, 0, 1);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("zero radius"));
  }
  try {
    EllipseArcFeature(Vec3::Zero(), Vec3(1, 0, 0), Vec3::Zero(), 0, 1);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("zero radius"));
  }
}

TEST(EllipseArcFeature, EmptyOrBadRangeIsInputError) {
  try {
    EllipseArcFeature::circleArc(Vec3::Zero(), Vec3::UnitZ(), 1.0, 1.0, 1.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("empty angle range"));
  }
  EXPECT_THROW(EllipseArcFeature::circleArc(Vec3::Zero(), Vec3::UnitZ(), 1.0, 0, 7.0), InputError);
  try {
    EllipseArcFeature(Vec3::Zero(), Vec3(1, 0, 0), Vec3(1, 1, 0), 0, 1);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not orthogonal"));
  }
  EXPECT_THROW(EllipseArcFeature::circleArc(Vec3::Zero(), Vec3::Zero(), 1.0, 0, 1), InputError);
}

}  // namespace
}  // namespace viscon
