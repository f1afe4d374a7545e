#include "viscon/robot/manipulability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "robot/robot_test_util.h"
#include "viscon/common/error.h"
#include "viscon/robot/puma560.h"

namespace viscon {
namespace {

TEST(Manipulability, PumaAtQnMatchesPublishedValues) {
  const DhChain puma = puma560::model();
  KinematicsWorkspace ws(puma);
  const Manipulability m = manipulability(puma.pointJacobian(puma560::qn(), Vec3::Zero(), ws));
  EXPECT_NEAR(m.yoshikawa, 0.0786, 1e-4);
  EXPECT_NEAR(m.translational, 0.111181, 1e-4);
  EXPECT_NEAR(m.rotational, 2.44949, 1e-4);
  // The rotational value is exactly sqrt(6): with joints 2 and 3 parallel, det(J_w J_wᵀ) is
  // a sum of squared 3x3 minors of unit axes (Cauchy–Binet).
  EXPECT_NEAR(m.rotational, std::sqrt(6.0), 1e-12);
}

TEST(Manipulability, EqualsSqrtDetJJtAtRandomConfigurations) {
  const DhChain puma = puma560::model();
  KinematicsWorkspace ws(puma);
  std::mt19937_64 rng(5);
  for (int n = 0; n < 100; ++n) {
    const JointVector q = test::randomJoints(rng);
    const Vec3 point(0.0, 0.0, 0.1);
    const Mat6 j = puma.pointJacobian(q, point, ws);
    const Manipulability m = manipulability(j);
    const Eigen::MatrixXd jd = j;  // independent, dynamic-size evaluation
    EXPECT_NEAR(m.yoshikawa, std::sqrt(std::max(0.0, (jd * jd.transpose()).determinant())),
                1e-10);
    const Eigen::MatrixXd jv = jd.topRows(3), jw = jd.bottomRows(3);
    EXPECT_NEAR(m.translational, std::sqrt((jv * jv.transpose()).determinant()), 1e-12);
    EXPECT_NEAR(m.rotational, std::sqrt((jw * jw.transpose()).determinant()), 1e-12);
    EXPECT_DOUBLE_EQ(yoshikawaMeasure(j.topRows<3>()), m.translational);
    // |det J| does not depend on the reference point; the translational measure does.
    EXPECT_NEAR(manipulability(puma.pointJacobian(q, Vec3::Zero(), ws)).yoshikawa, m.yoshikawa,
                1e-12);
  }
}

TEST(Manipulability, ZeroAtTheWristSingularity) {
  const DhChain puma = puma560::model();
  KinematicsWorkspace ws(puma);
  const Manipulability m = manipulability(puma.pointJacobian(puma560::qz(), Vec3::Zero(), ws));
  EXPECT_LT(m.yoshikawa, 1e-14);
  EXPECT_LT(m.rotational, 1e-7);  // J_w has rank 2: axes 4 and 6 coincide, 2 and 3 parallel
  EXPECT_GT(m.translational, 0.01);
}

TEST(Manipulability, RejectsNonFiniteJacobians) {
  Mat6 j = Mat6::Identity();
  j(2, 3) = std::nan("");
  EXPECT_THROW(manipulability(j), InputError);
  EXPECT_THROW(yoshikawaMeasure(j.topRows<3>()), InputError);
}

}  // namespace
}  // namespace viscon
