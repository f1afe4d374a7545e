#include "viscon/robot/puma560.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "viscon/common/error.h"
#include "viscon/robot/manipulability.h"

namespace viscon {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Puma560, DhTableIsTheStandardOne) {
  const auto links = puma560::dhTable();
  const double a[] = {0, 0.4318, 0.0203, 0, 0, 0};
  const double d[] = {0, 0, 0.15005, 0.4318, 0, 0};
  const double alpha[] = {kPi / 2, 0, -kPi / 2, kPi / 2, -kPi / 2, 0};
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_EQ(links[i].a, a[i]);
    EXPECT_EQ(links[i].d, d[i]);
    EXPECT_EQ(links[i].alpha, alpha[i]);
    EXPECT_EQ(links[i].offset, 0.0);
  }
}

TEST(Puma560, ForwardKinematicsAtKnownConfigurations) {
  const DhChain puma = puma560::model();
  KinematicsWorkspace ws(puma);
  // DESIGN §4's published value.
  const Pose tz = puma.toolPose(puma560::qz(), ws);
  EXPECT_NEAR(tz.position.x(), 0.4521, 1e-4);
  EXPECT_NEAR(tz.position.y(), -0.15005, 1e-4);
  EXPECT_NEAR(tz.position.z(), 0.4318, 1e-4);
  // And exactly what the table says: (a2 + a3, -d3, d4), the tool frame's z along +z0.
  EXPECT_NEAR((tz.position - Vec3(0.4318 + 0.0203, -0.15005, 0.4318)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((tz.rotation - Mat3::Identity()).norm(), 0.0, 1e-15);
  // qr: the arm straight up, the flange at height a2 + d4 above joint 2.
  const Pose tr = puma.toolPose(puma560::qr(), ws);
  EXPECT_NEAR((tr.position - Vec3(0.0203, -0.15005, 0.8636)).norm(), 0.0, 1e-12);
  // qs: the arm stretched along x.
  const Pose ts = puma.toolPose(puma560::qs(), ws);
  EXPECT_NEAR((ts.position - Vec3(0.8636, -0.15005, -0.0203)).norm(), 0.0, 1e-12);
}

TEST(Puma560, JointLimitsAndNamedConfigurations) {
  const JointLimits limits = puma560::jointLimits();
  const double deg = kPi / 180;
  const double lo[] = {-160, -45, -225, -110, -100, -266};
  const double hi[] = {160, 225, 45, 170, 100, 266};
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_NEAR(limits.lower()[i], lo[i] * deg, 1e-15);
    EXPECT_NEAR(limits.upper()[i], hi[i] * deg, 1e-15);
  }
  EXPECT_TRUE(limits.contains(puma560::qz()));
  EXPECT_TRUE(limits.contains(puma560::qr()));
  EXPECT_TRUE(limits.contains(puma560::qs()));
  // qn's literal q3 = π is outside [−225°, 45°]; the same pose with q3 = −π is inside.
  EXPECT_EQ(limits.firstViolation(puma560::qn()), 2);
  EXPECT_THAT([&] { limits.check(puma560::qn(), "qn"); },
              ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                  ::testing::HasSubstr("qn: joint 3 = 180 deg"),
                  ::testing::HasSubstr("[-225, 45] deg"))));
  JointVector qn_wrapped = puma560::qn();
  qn_wrapped[2] = -kPi;
  EXPECT_TRUE(limits.contains(qn_wrapped));
  const DhChain puma = puma560::model();
  EXPECT_EQ(puma.limits().lower(), limits.lower());
  KinematicsWorkspace ws(puma);
  EXPECT_LT((puma.toolPose(qn_wrapped, ws).matrix() - puma.toolPose(puma560::qn(), ws).matrix())
                .norm(), 1e-14);
}

TEST(Puma560, SingularAndNominalConfigurations) {
  const DhChain puma = puma560::model();
  KinematicsWorkspace ws(puma);
  for (const JointVector& q : {puma560::qz(), puma560::qr(), puma560::qs()}) {
    EXPECT_LT(manipulability(puma.pointJacobian(q, Vec3::Zero(), ws)).yoshikawa, 1e-12);
  }
  EXPECT_GT(manipulability(puma.pointJacobian(puma560::qn(), Vec3::Zero(), ws)).yoshikawa, 0.05);
}

}  // namespace
}  // namespace viscon
