// The correction step of paper Fig. 2 against direct computations: the camera's J_v⁻¹,
// finite differences of the true image, and the DLS identity J_m q̇ = v.
#include "viscon/control/correction_step.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "control/servo_scene.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

using namespace control_test;

struct Fixture {
  CorrectionStep step = controllerStep(0);  // exact model: truth = model
  KinematicsWorkspace ws{step.model()};
  JointVector q = startJoints();
  Vec3 p = step.model().pointPosition(q, pointInTool(), ws);
  ImageCoords image = step.camera().projectOrThrow(p);
  Vec2 measured{image.xi, image.xj};
  // 20 px right and 12 px up on the image plane.
  Vec2 error = Vec2(20, 12) * step.camera().sensor().pixel_width;
  Vec2 desired = measured + error;
};

Vec2 imageOf(const Camera& cam, const Vec3& x) {
  const ImageCoords c = cam.projectOrThrow(x);
  return Vec2(c.xi, c.xj);
}

TEST(CorrectionStep, CartesianCorrectionIsGainOverXkAlongIJ) {
  Fixture f;
  const CorrectionResult r = f.step.compute(f.q, f.measured, f.desired, Vec3::Zero(), f.ws);
  ASSERT_TRUE(r.ok);
  const Camera& cam = f.step.camera();
  // Written out: k (d_f − z)/d_f (e_I I + e_J J).
  const double depth = cam.depth(f.p);
  const Vec3 expected =
      10.0 * depth / cam.focalLength() * (f.error.x() * cam.axisI() + f.error.y() * cam.axisJ());
  EXPECT_LT((r.correction - expected).norm(), 1e-12 * expected.norm());
  EXPECT_NEAR(r.correction.dot(cam.axisK()), 0.0, 1e-14);
  EXPECT_NEAR(r.depth, depth, 1e-12);
  EXPECT_TRUE(r.image_error.isApprox(f.error, 1e-12));
}

TEST(CorrectionStep, CartesianMoveReducesImageErrorByGainDt) {
  // A motion ⊥ K keeps the depth, so eq. (1) is linear in it: moving P̂ by dt ṗ changes the
  // image by exactly k dt e.
  Fixture f;
  const CorrectionResult r = f.step.compute(f.q, f.measured, f.desired, Vec3::Zero(), f.ws);
  for (double dt : {1e-3, 1e-2, 0.05}) {
    const Vec2 e1 = f.desired - imageOf(f.step.camera(), f.p + dt * r.correction);
    const Vec2 predicted = (1.0 - 10.0 * dt) * f.error;
    EXPECT_LT((e1 - predicted).norm(), 1e-10 * f.error.norm()) << "dt " << dt;
  }
}

TEST(CorrectionStep, JointMoveReducesImageErrorToFirstOrder) {
  // Through the arm: q + dt q̇ moves P̂ by dt v + O(dt²), so the residual of the first-order
  // prediction shrinks four-fold when dt halves.
  Fixture f;
  const CorrectionResult r = f.step.compute(f.q, f.measured, f.desired, Vec3::Zero(), f.ws);
  ASSERT_EQ(r.damping, 0.0);
  double previous = 0;
  for (double dt : {4e-3, 2e-3, 1e-3}) {
    const Vec3 p1 = f.step.model().pointPosition(f.q + dt * r.qdot, pointInTool(), f.ws);
    const Vec2 e1 = f.desired - imageOf(f.step.camera(), p1);
    const double residual = (e1 - (1.0 - 10.0 * dt) * f.error).norm();
    std::printf("dt %.0e: first-order residual %.3e m (|e| = %.3e m)\n", dt, residual,
                f.error.norm());
    EXPECT_LT(residual, 0.02 * 10.0 * dt * f.error.norm());
    if (previous > 0) {
      EXPECT_NEAR(previous / residual, 4.0, 0.4);
    }
    previous = residual;
  }
}

TEST(CorrectionStep, JointRatesReproduceNominalPlusCorrection) {
  Fixture f;
  const Vec3 nominal(0.03, -0.02, 0.01);
  const CorrectionResult r = f.step.compute(f.q, f.measured, f.desired, nominal, f.ws);
  const Mat36 J = f.step.model().positionJacobian(f.q, pointInTool(), f.ws);
  EXPECT_LT((J * r.qdot - (nominal + r.correction)).norm(), 1e-12);
  EXPECT_LT((r.velocity - (nominal + r.correction)).norm(), 1e-15);
  EXPECT_EQ(r.damping, 0.0);
  EXPECT_GT(r.min_singular_value, f.step.options().dls.singular_threshold);
}

TEST(CorrectionStep, JointMappingEqualsTheRobotModulesDls) {
  // toJoints solves through the 3×3 J Jᵀ; DampedLeastSquares::solve through the 3×6 SVD.
  Fixture f;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int damped = 0;
  for (int n = 0; n < 400; ++n) {
    JointVector q;
    for (int i = 0; i < kArmJoints; ++i) q[i] = u(rng);
    if (n == 0) q = puma560::qs();
    if (n == 1) q = puma560::qz();
    const PointEstimate est = f.step.estimate(q, f.ws);
    const Vec3 v(u(rng), u(rng), u(rng));
    CorrectionResult ours;
    f.step.toJoints(est, 0.1 * v, ours);
    const DlsResult ref = f.step.solver().solve(est.jacobian, ours.velocity);
    EXPECT_LT((ours.qdot - ref.qdot).norm(), 1e-9 * (1.0 + ref.qdot.norm())) << n;
    EXPECT_NEAR(ours.min_singular_value, ref.min_singular_value, 1e-7) << n;
    EXPECT_NEAR(ours.damping, ref.damping, 1e-6) << n;
    damped += ref.damped();
  }
  EXPECT_GT(damped, 0);  // the damped branch was exercised
}

TEST(CorrectionStep, PixelsAndMetresAgree) {
  Fixture f;
  const Camera& cam = f.step.camera();
  const CorrectionResult a = f.step.compute(f.q, f.measured, f.desired, Vec3::Zero(), f.ws);
  const CorrectionResult b = f.step.computeFromPixels(f.q, cam.toPixel(f.measured),
                                                      cam.toPixel(f.desired), Vec3::Zero(), f.ws);
  EXPECT_LT((a.qdot - b.qdot).norm(), 1e-9 * a.qdot.norm());
  EXPECT_LT((a.correction - cam.correctionFromPixels(f.image, Vec2(20, -12), 10.0)).norm(),
            1e-9 * a.correction.norm());  // +12 px along J is −12 px in v
}

TEST(CorrectionStep, SpeedIsCapped) {
  Fixture f;
  const CorrectionResult r = f.step.compute(f.q, f.measured, f.desired, Vec3(10.0, 0, 0), f.ws);
  EXPECT_NEAR(r.velocity.norm(), f.step.options().max_speed, 1e-12);
}

TEST(CorrectionStep, DampingIsReportedNearTheElbowSingularity) {
  Fixture f;
  // qs: stretched arm, the elbow singularity (σ_min of J_m is only the 10 cm tool lever
  // times the wrist's share); P̂ still has an image.
  const JointVector qs = puma560::qs();
  const Vec3 p = f.step.model().pointPosition(qs, pointInTool(), f.ws);
  ASSERT_TRUE(f.step.camera().project(p).ok());
  const CorrectionResult r =
      f.step.compute(qs, imageOf(f.step.camera(), p), imageOf(f.step.camera(), p) + f.error,
                     Vec3(0.02, 0, 0), f.ws);
  ASSERT_TRUE(r.ok);
  std::printf("at qs: sigma_min %.3e m/rad, damping %.4f m/rad\n", r.min_singular_value, r.damping);
  EXPECT_LT(r.min_singular_value, f.step.options().dls.singular_threshold);
  EXPECT_GT(r.damping, 0.0);
  EXPECT_DOUBLE_EQ(r.damping, f.step.solver().dampingFor(r.min_singular_value));
  EXPECT_TRUE(r.qdot.allFinite());
  EXPECT_LT(r.qdot.norm(), r.velocity.norm() / f.step.options().dls.singular_threshold + 1e-9);
}

TEST(CorrectionStep, PointBehindTheCameraGivesNoCommand) {
  // A camera looking away from the arm: the model P̂ is behind it.
  const Camera away = Camera::lookAt(Vec3(1.3, -0.7, 0.45), Vec3(2.0, -1.2, 0.8), Vec3::UnitZ(),
                                     0.008, trueCamera().sensor());
  const CorrectionStep step(trueArm(), away, pointInTool());
  KinematicsWorkspace ws(step.model());
  const CorrectionResult r =
      step.compute(startJoints(), Vec2::Zero(), Vec2(1e-4, 0), Vec3(0.1, 0, 0), ws);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.qdot, JointVector::Zero());
}

TEST(CorrectionStep, InvalidOptionsThrowNamingTheField) {
  CorrectionOptions bad;
  bad.gain = -1;
  try {
    CorrectionStep(trueArm(), trueCamera(), pointInTool(), bad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gain"), std::string::npos);
  }
  bad = CorrectionOptions{};
  bad.max_speed = 0;
  EXPECT_THROW(CorrectionStep(trueArm(), trueCamera(), pointInTool(), bad), InputError);
}

}  // namespace
}  // namespace viscon
