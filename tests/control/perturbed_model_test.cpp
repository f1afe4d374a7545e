#include "viscon/control/perturbed_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "control/servo_scene.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

using namespace control_test;

TEST(PerturbedModel, MagnitudesAreExactlyAsRequested) {
  const DhChain arm = trueArm();
  const Camera cam = trueCamera();
  const PerturbationOptions opt;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const PerturbedModel m = perturbedModel(arm, cam, opt, seed);
    for (int i = 0; i < kArmJoints; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const DhLink& a = arm.links()[k];
      const DhLink& b = m.arm.links()[k];
      EXPECT_NEAR(std::abs(m.length_scale[k] - 1.0), 0.02, 1e-15);
      EXPECT_NEAR(b.a, a.a * m.length_scale[k], 1e-15);
      EXPECT_NEAR(b.d, a.d * m.length_scale[k], 1e-15);
      EXPECT_EQ(b.alpha, a.alpha);
      EXPECT_LE(std::abs(b.offset - a.offset), opt.joint_offset);
      EXPECT_NEAR(b.offset - a.offset, m.offset_error[k], 1e-15);
    }
    EXPECT_NEAR((m.camera.centre() - cam.centre()).norm(), 0.01, 1e-12);
    // The rotation between the two orientations is 1°.
    Mat3 r0, r1;
    r0 << cam.axisI(), cam.axisJ(), cam.axisK();
    r1 << m.camera.axisI(), m.camera.axisJ(), m.camera.axisK();
    EXPECT_NEAR(Eigen::AngleAxisd(r1 * r0.transpose()).angle(), opt.camera_angle, 1e-9);
    EXPECT_EQ(m.camera.focalLength(), cam.focalLength());
  }
}

TEST(PerturbedModel, SameSeedSameModelOtherSeedOtherModel) {
  const PerturbedModel a = perturbedModel(trueArm(), trueCamera(), {}, 7);
  const PerturbedModel b = perturbedModel(trueArm(), trueCamera(), {}, 7);
  const PerturbedModel c = perturbedModel(trueArm(), trueCamera(), {}, 8);
  EXPECT_EQ(a.offset_error, b.offset_error);
  EXPECT_EQ(a.camera.centre(), b.camera.centre());
  EXPECT_NE(a.offset_error, c.offset_error);
}

TEST(PerturbedModel, ModelPutsPointCentimetresAway) {
  // The size of the kinematic error the servo has to overcome.
  const DhChain arm = trueArm();
  const PerturbedModel m = perturbedModel(arm, trueCamera(), {}, 1);
  KinematicsWorkspace w0(arm), w1(m.arm);
  const Vec3 p0 = arm.pointPosition(startJoints(), pointInTool(), w0);
  const Vec3 p1 = m.arm.pointPosition(startJoints(), pointInTool(), w1);
  std::printf("model error of P̂ at the start: %.1f mm\n", 1e3 * (p1 - p0).norm());
  EXPECT_GT((p1 - p0).norm(), 0.005);
  EXPECT_LT((p1 - p0).norm(), 0.06);
}

TEST(PerturbedModel, InvalidOptionsThrow) {
  PerturbationOptions bad;
  bad.link_length_fraction = 1.5;
  EXPECT_THROW(perturbedModel(trueArm(), trueCamera(), bad, 1), InputError);
}

}  // namespace
}  // namespace viscon
