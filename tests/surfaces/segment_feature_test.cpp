#include "viscon/surfaces/segment_feature.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

TEST(SegmentFeature, EvaluatesLineAndDerivative) {
  const SegmentFeature s(Vec3(1, 2, 3), Vec3(4, 6, 3));
  EXPECT_TRUE(s.point(0).isApprox(Vec3(1, 2, 3)));
  EXPECT_TRUE(s.point(1).isApprox(Vec3(4, 6, 3)));
  EXPECT_TRUE(s.point(0.25).isApprox(Vec3(1.75, 3, 3)));
  EXPECT_NEAR(s.length(), 5.0, 1e-15);
  const double h = 1e-6;
  const Vec3 fd = (s.point(0.3 + h) - s.point(0.3 - h)) / (2 * h);
  EXPECT_NEAR((fd - s.derivative(0.3)).norm(), 0.0, 1e-8);
  EXPECT_EQ(s.tauMin(), 0.0);
  EXPECT_EQ(s.tauMax(), 1.0);
}

TEST(SegmentFeature, ZeroLengthIsInputError) {
  try {
    SegmentFeature(Vec3(1, 1, 1), Vec3(1, 1, 1 + 1e-14));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("zero length"));
  }
  EXPECT_NO_THROW(SegmentFeature(Vec3(1, 1, 1), Vec3(1, 1, 1 + 1e-9)));
  EXPECT_THROW(SegmentFeature(Vec3(0, 0, 0), Vec3(0, 0, 0)), InputError);
}

TEST(SegmentFeature, NonFiniteIsInputError) {
  try {
    SegmentFeature(Vec3(std::nan(""), 0, 0), Vec3(1, 0, 0));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("segment feature start a"));
  }
}

}  // namespace
}  // namespace viscon
