#include "viscon/robot/dh_chain.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "robot/robot_test_util.h"
#include "viscon/common/error.h"
#include "viscon/robot/puma560.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;
using test::handForward;
using test::randomJoints;

// A tool transform and a distinguished point with all components non-zero, so that every
// term of the point Jacobian is exercised.
Pose someTool() {
  return Pose{Eigen::AngleAxisd(0.4, Vec3(0.3, -1.0, 0.5).normalized()).toRotationMatrix(),
              Vec3(0.01, -0.02, 0.11)};
}
const Vec3 kPoint(0.03, 0.015, 0.06);

// The PUMA with a wrong kinematic model (DESIGN §4): perturbed lengths and joint offsets.
DhChain perturbedPuma() {
  auto links = puma560::dhTable();
  links[1].a += 0.004;
  links[2].d -= 0.003;
  links[3].d += 0.005;
  links[1].offset = 0.01;
  links[4].offset = -0.02;
  return DhChain(links, JointLimits::unlimited(), someTool(), "perturbed PUMA");
}

TEST(DhChain, KdlForwardKinematicsMatchesHandMultipliedDhMatrices) {
  std::mt19937_64 rng(7);
  for (const DhChain& chain : {puma560::model(), perturbedPuma()}) {
    KinematicsWorkspace ws(chain);
    for (int n = 0; n < 500; ++n) {
      const JointVector q = randomJoints(rng);
      const Eigen::Matrix4d expected = handForward(chain.links(), q) * chain.tool().matrix();
      const Eigen::Matrix4d got = chain.toolPose(q, ws).matrix();
      ASSERT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-12) << chain.name() << " at n=" << n;
    }
  }
}

TEST(DhChain, PointPositionIsToolPoseApplied) {
  const DhChain chain = perturbedPuma();
  KinematicsWorkspace ws(chain);
  const JointVector q = puma560::qn();
  const Pose t = chain.toolPose(q, ws);
  EXPECT_LT((chain.pointPosition(q, kPoint, ws) - (t.rotation * kPoint + t.position)).norm(),
            1e-15);
}

// Central differences of our own forward kinematics: columns of the linear block from the
// point's position, of the angular block from log(R(q+h) R(q−h)ᵀ) / 2h.
Mat6 finiteDifferenceJacobian(const DhChain& chain, KinematicsWorkspace& ws,
                              const JointVector& q, const Vec3& point) {
  const double h = 1e-6;
  Mat6 j;
  for (int i = 0; i < kArmJoints; ++i) {
    JointVector qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Pose tp = chain.toolPose(qp, ws), tm = chain.toolPose(qm, ws);
    j.col(i).head<3>() = ((tp * point) - (tm * point)) / (2 * h);
    const Eigen::AngleAxisd aa(Mat3(tp.rotation * tm.rotation.transpose()));
    j.col(i).tail<3>() = aa.axis() * aa.angle() / (2 * h);
  }
  return j;
}

TEST(DhChain, PointJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(11);
  for (const DhChain& chain : {puma560::model(), perturbedPuma()}) {
    KinematicsWorkspace ws(chain);
    for (int n = 0; n < 300; ++n) {
      const JointVector q = randomJoints(rng);
      const Vec3 point = n % 2 ? kPoint : Vec3::Zero();
      const Mat6 j = chain.pointJacobian(q, point, ws);
      const Mat6 fd = finiteDifferenceJacobian(chain, ws, q, point);
      const double scale = std::max(1.0, j.cwiseAbs().maxCoeff());
      ASSERT_LT((j - fd).cwiseAbs().maxCoeff(), 1e-7 * scale) << chain.name() << " n=" << n;
    }
  }
}

TEST(DhChain, PositionJacobianAndPointKinematicsAgree) {
  const DhChain chain = perturbedPuma();
  KinematicsWorkspace ws(chain);
  std::mt19937_64 rng(3);
  const JointVector q = randomJoints(rng);
  const PointKinematics k = chain.pointKinematics(q, kPoint, ws);
  EXPECT_EQ(chain.positionJacobian(q, kPoint, ws), k.jacobian.topRows<3>());
  EXPECT_EQ(chain.pointJacobian(q, kPoint, ws), k.jacobian);
  // pointKinematics runs its own closed-form DH recursion; toolPose goes through KDL: two
  // implementations that agree to rounding.
  EXPECT_LT((k.point - chain.pointPosition(q, kPoint, ws)).norm(), 1e-12);
  EXPECT_LT((k.tool.matrix() - chain.toolPose(q, ws).matrix()).norm(), 1e-12);
  // The angular block does not depend on the point.
  EXPECT_EQ(k.jacobian.bottomRows<3>(), chain.pointJacobian(q, Vec3::Zero(), ws).bottomRows<3>());
}

TEST(DhChain, ClosedFormKinematicsAgreesWithKdlEverywhere) {
  std::mt19937_64 rng(19);
  for (const DhChain& chain : {puma560::model(), perturbedPuma()}) {
    KinematicsWorkspace ws(chain);
    for (int n = 0; n < 500; ++n) {
      const JointVector q = randomJoints(rng);
      const PointKinematics k = chain.pointKinematics(q, kPoint, ws);
      ASSERT_LT((k.tool.matrix() - chain.toolPose(q, ws).matrix()).cwiseAbs().maxCoeff(), 1e-12);
      ASSERT_LT((k.point - chain.pointPosition(q, kPoint, ws)).norm(), 1e-12);
    }
  }
}

TEST(DhChain, ToolOffsetEqualsPointOffset) {
  // A tool translated by p and P̂ = 0 is the same point as no tool and P̂ = p.
  const Vec3 p(0.0, 0.02, 0.1);
  const DhChain bare = puma560::model();
  const DhChain tooled = bare.withTool(Pose::translation(p));
  KinematicsWorkspace wb(bare), wt(tooled);
  const JointVector q = puma560::qn();
  EXPECT_LT((bare.pointJacobian(q, p, wb) - tooled.pointJacobian(q, Vec3::Zero(), wt))
                .cwiseAbs().maxCoeff(), 1e-14);
}

TEST(DhChain, CopiesShareAWorkspaceOthersDoNot) {
  const DhChain chain = puma560::model();
  const DhChain copy = chain;  // NOLINT(performance-unnecessary-copy-initialization)
  KinematicsWorkspace ws(chain);
  EXPECT_NO_THROW(copy.toolPose(puma560::qz(), ws));
  const DhChain other = puma560::model();
  try {
    other.toolPose(puma560::qz(), ws);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("different chain"));
  }
  KinematicsWorkspace moved = std::move(ws);
  EXPECT_NO_THROW(chain.toolPose(puma560::qz(), moved));
}

TEST(DhChain, BadInputNamesTheProblem) {
  const DhChain chain = puma560::model();
  KinematicsWorkspace ws(chain);
  JointVector q = puma560::qn();
  q[2] = std::nan("");
  try {
    chain.pointJacobian(q, Vec3::Zero(), ws);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint vector q: joint 3 is NaN"));
  }
  q[2] = INFINITY;
  EXPECT_THROW(chain.toolPose(q, ws), InputError);
  try {
    chain.pointKinematics(puma560::qn(), Vec3(0, std::nan(""), 0), ws);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("distinguished point"));
  }
  EXPECT_THROW(chain.positionJacobian(puma560::qn(), Vec3(INFINITY, 0, 0), ws), InputError);

  auto links = puma560::dhTable();
  links[1].a = std::nan("");
  try {
    DhChain bad(links, JointLimits::unlimited());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("link 2"));
  }
  Pose tool = Pose::identity();
  tool.position.z() = INFINITY;
  EXPECT_THROW(puma560::model(tool), InputError);
  tool = Pose::identity();
  tool.rotation *= 2.0;
  try {
    puma560::model(tool);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tool transform"));
  }
}

TEST(JointVectorInput, WrongSizeAndNaNAreRejected) {
  const std::vector<double> five{0, 0, 0, 0, 0};
  try {
    toJointVector(five, "scene key robot.q0");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scene key robot.q0: expected 6 joint angles"));
    EXPECT_THAT(e.what(), HasSubstr("got 5"));
  }
  const std::vector<double> nan{0, 0, 0, 0, std::nan(""), 0};
  EXPECT_THAT([&] { toJointVector(nan, "q0"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("joint 5 is NaN")));
  const std::vector<double> ok{1, 2, 3, 4, 5, 6};
  EXPECT_EQ(toJointVector(ok, "q0")[5], 6.0);
}

}  // namespace
}  // namespace viscon
