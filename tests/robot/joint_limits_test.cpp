#include "viscon/robot/joint_limits.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

JointLimits someLimits() {
  JointVector lo, hi;
  lo << -1, -2, -3, -1, -1, -1;
  hi << 1, 2, 0.5, 1, 1, 1;
  return JointLimits(lo, hi);
}

std::string messageOf(const JointLimits& limits, const JointVector& q) {
  try {
    limits.check(q, "start configuration");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JointLimits, ContainsIsClosed) {
  const JointLimits l = someLimits();
  EXPECT_TRUE(l.contains(JointVector::Zero()));
  EXPECT_TRUE(l.contains(l.lower()));
  EXPECT_TRUE(l.contains(l.upper()));
  JointVector q = JointVector::Zero();
  q[2] = 0.5 + 1e-12;
  EXPECT_FALSE(l.contains(q));
  EXPECT_EQ(l.firstViolation(q), 2);
}

TEST(JointLimits, CheckNamesTheJointValueAndRange) {
  const JointLimits l = someLimits();
  JointVector q = JointVector::Zero();
  q[3] = 1.5;
  const std::string m = messageOf(l, q);
  EXPECT_THAT(m, HasSubstr("start configuration"));
  EXPECT_THAT(m, HasSubstr("joint 4"));
  EXPECT_THAT(m, HasSubstr("85.9437 deg"));   // 1.5 rad
  EXPECT_THAT(m, HasSubstr("[-57.2958, 57.2958] deg"));
  EXPECT_NO_THROW(l.check(JointVector::Zero(), "q"));
}

TEST(JointLimits, NaNIsNeverInside) {
  const JointLimits l = JointLimits::unlimited();
  JointVector q = JointVector::Zero();
  EXPECT_TRUE(l.contains(q));
  q[5] = std::nan("");
  EXPECT_FALSE(l.contains(q));
  EXPECT_THAT(messageOf(l, q), HasSubstr("joint 6 = NaN"));
}

TEST(JointLimits, BadRangesAreRejectedByJoint) {
  JointVector lo = JointVector::Zero(), hi = JointVector::Ones();
  lo[1] = 2.0;
  try {
    JointLimits bad(lo, hi);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint 2"));
  }
  lo[1] = std::nan("");
  EXPECT_THROW(JointLimits(lo, hi), InputError);
}

TEST(JointLimits, ClampAndDegrees) {
  const JointLimits l = JointLimits::fromDegrees(JointVector::Constant(-90),
                                                 JointVector::Constant(90));
  EXPECT_NEAR(l.upper()[0], std::numbers::pi / 2, 1e-15);
  JointVector q = JointVector::Constant(3.0);
  q[0] = -3.0;
  const JointVector c = l.clamp(q);
  EXPECT_DOUBLE_EQ(c[0], -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(c[1], std::numbers::pi / 2);
  EXPECT_TRUE(l.contains(c));
}

}  // namespace
}  // namespace viscon
