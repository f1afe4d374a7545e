#include "viscon/robot/damped_least_squares.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "robot/robot_test_util.h"
#include "viscon/common/error.h"
#include "viscon/robot/puma560.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

const Vec3 kPoint(0.0, 0.0, 0.08);

Vec6 randomTwist(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 0.3);
  Vec6 x;
  for (int i = 0; i < 6; ++i) x[i] = n(rng);
  return x;
}

double minSingular(const Eigen::MatrixXd& j) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(j).singularValues().minCoeff();
}

TEST(DampedLeastSquares, EqualsTheExactInverseAwayFromSingularities) {
  const DhChain puma = puma560::model();
  KinematicsWorkspace ws(puma);
  const DampedLeastSquares dls;
  std::mt19937_64 rng(21);
  int tested = 0;
  while (tested < 200) {
    const JointVector q = test::randomJoints(rng);
    const Mat6 j = puma.pointJacobian(q, kPoint, ws);
    if (minSingular(j) < 2 * dls.options().singular_threshold) continue;
    ++tested;
    const Vec6 x = randomTwist(rng);
    const DlsResult r = dls.solve(j, x);
    EXPECT_EQ(r.damping, 0.0);
    EXPECT_FALSE(r.damped());
    EXPECT_NEAR(r.min_singular_value, minSingular(j), 1e-12);
    const JointVector exact = j.fullPivLu().solve(x);
    ASSERT_LT((r.qdot - exact).norm(), 1e-9 * std::max(1.0, exact.norm())) << "n=" << tested;
  }
}

TEST(DampedLeastSquares, PositionOnlyEqualsTheMinimumNormSolution) {
  const DhChain puma = puma560::model();
  KinematicsWorkspace ws(puma);
  const DampedLeastSquares dls;
  std::mt19937_64 rng(22);
  int tested = 0;
  while (tested < 200) {
    const JointVector q = test::randomJoints(rng);
    const Mat36 j = puma.positionJacobian(q, kPoint, ws);
    if (minSingular(j) < 2 * dls.options().singular_threshold) continue;
    ++tested;
    const Vec3 p = randomTwist(rng).head<3>();
    const DlsResult r = dls.solve(j, p);
    EXPECT_EQ(r.damping, 0.0);
    const JointVector exact = j.transpose() * (j * j.transpose()).ldlt().solve(p);
    ASSERT_LT((r.qdot - exact).norm(), 1e-9 * std::max(1.0, exact.norm()));
    EXPECT_LT((j * r.qdot - p).norm(), 1e-12);
  }
}

// At an exact singularity: damping on, a finite answer that solves the damped normal
// equations (JᵀJ + λ²I) q̇ = Jᵀẋ, and a residual no worse than the damped objective of the
// pseudo-inverse (least-squares, minimum-norm) solution.
void expectGoodSingularSolve(const Mat6& j, const Vec6& x, const DlsResult& r,
                             const DlsOptions& o) {
  EXPECT_GT(r.damping, 0.0);
  EXPECT_LE(r.damping, o.max_damping);
  EXPECT_TRUE(r.qdot.allFinite());
  EXPECT_LT(r.min_singular_value, 1e-9);
  const double l2 = r.damping * r.damping;
  const Vec6 normal = (j.transpose() * j + l2 * Mat6::Identity()) * r.qdot - j.transpose() * x;
  EXPECT_LT(normal.norm(), 1e-12 * std::max(1.0, x.norm()));
  const Eigen::MatrixXd jd = j;
  const Eigen::VectorXd pinv = jd.completeOrthogonalDecomposition().solve(Eigen::VectorXd(x));
  const double objective_dls = (j * r.qdot - x).squaredNorm() + l2 * r.qdot.squaredNorm();
  const double objective_pinv = (jd * pinv - x).squaredNorm() + l2 * pinv.squaredNorm();
  EXPECT_LE(objective_dls, objective_pinv + 1e-12);
  // Along each left singular vector u_i the residual is exactly the damped fraction
  // λ²/(σ_i² + λ²) of ẋ's component (independent, dynamic-size SVD).
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jd, Eigen::ComputeFullU);
  const Eigen::VectorXd ur = svd.matrixU().transpose() * Eigen::VectorXd(j * r.qdot - x);
  const Eigen::VectorXd ux = svd.matrixU().transpose() * Eigen::VectorXd(x);
  for (int i = 0; i < 6; ++i) {
    const double s2 = svd.singularValues()[i] * svd.singularValues()[i];
    EXPECT_NEAR(ur[i], -l2 / (s2 + l2) * ux[i], 1e-10) << "direction " << i;
  }
}

TEST(DampedLeastSquares, FiniteAndDampedAtSingularConfigurations) {
  const DhChain puma = puma560::model();
  KinematicsWorkspace ws(puma);
  const DampedLeastSquares dls;
  std::mt19937_64 rng(23);
  for (const JointVector& q : {puma560::qz(), puma560::qr(), puma560::qs()}) {
    const Mat6 j = puma.pointJacobian(q, kPoint, ws);
    for (int n = 0; n < 20; ++n) {
      const Vec6 x = randomTwist(rng);
      const DlsResult r = dls.solve(j, x);
      expectGoodSingularSolve(j, x, r, dls.options());
    }
    // A velocity the arm can produce is reproduced closely even at the singularity.
    const JointVector qdot_true = JointVector::Constant(0.1);
    const Vec6 reachable = j * qdot_true;
    const DlsResult r = dls.solve(j, reachable);
    EXPECT_LT((j * r.qdot - reachable).norm(), 0.05 * reachable.norm());
  }
  // The fully stretched arm for the position task alone (elbow singular).
  const Mat36 jp = puma.positionJacobian(puma560::qs(), Vec3::Zero(), ws);
  const DlsResult r = dls.solve(jp, Vec3(1.0, 0.0, 0.0));  // straight out: unreachable
  EXPECT_GT(r.damping, 0.0);
  EXPECT_TRUE(r.qdot.allFinite());
}

TEST(DampedLeastSquares, JointRatesStayBoundedApproachingTheWristSingularity) {
  const DhChain puma = puma560::model();
  KinematicsWorkspace ws(puma);
  const DampedLeastSquares dls;  // with λ_max = ε the gain σ/(σ²+λ²) never exceeds 1/ε
  Vec6 x;
  x << 0.1, -0.05, 0.02, 0.3, 0.2, -0.1;
  JointVector q = puma560::qn();
  for (double q5 = 0.3; q5 >= 0.0; q5 -= 0.001) {
    q[4] = q5;
    const DlsResult r = dls.solve(puma.pointJacobian(q, kPoint, ws), x);
    ASSERT_TRUE(r.qdot.allFinite());
    ASSERT_LE(r.qdot.norm(), x.norm() / dls.options().singular_threshold * (1 + 1e-9));
  }
}

TEST(DampedLeastSquares, DampingSchedule) {
  const DampedLeastSquares dls(DlsOptions{0.1, 0.04});
  EXPECT_DOUBLE_EQ(dls.dampingFor(0.0), 0.04);
  EXPECT_DOUBLE_EQ(dls.dampingFor(0.1), 0.0);
  EXPECT_DOUBLE_EQ(dls.dampingFor(0.5), 0.0);
  EXPECT_NEAR(dls.dampingFor(0.05), 0.04 * std::sqrt(0.75), 1e-15);
  double previous = dls.dampingFor(0.0);
  for (double s = 0.001; s < 0.12; s += 0.001) {
    const double l = dls.dampingFor(s);
    EXPECT_LE(l, previous);
    previous = l;
  }
}

TEST(DampedLeastSquares, BadInputNamesTheProblem) {
  EXPECT_THAT([] { DampedLeastSquares(DlsOptions{0.0, 0.1}); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("singular_threshold")));
  EXPECT_THAT([] { DampedLeastSquares(DlsOptions{0.1, std::nan("")}); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("max_damping")));
  std::string why;
  EXPECT_FALSE((DlsOptions{0.1, -1.0}).isValid(&why));
  EXPECT_THAT(why, HasSubstr("max_damping"));
  EXPECT_TRUE(DlsOptions{}.isValid(nullptr));
  const DampedLeastSquares dls;
  Mat6 j = Mat6::Identity();
  Vec6 x = Vec6::Ones();
  x[4] = INFINITY;
  EXPECT_THAT([&] { dls.solve(j, x); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("spatial velocity")));
  j(0, 0) = std::nan("");
  EXPECT_THAT([&] { dls.solve(j, Vec6::Ones()); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("Jacobian")));
}

}  // namespace
}  // namespace viscon
