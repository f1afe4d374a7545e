// The eye-to-hand correction against ViSP (through visp_oracle.h), an independent implementation of
// image-based visual servoing: vpServo with EYETOHAND_L_cVe_eJe, q̇ = λ (L cVe eJe)⁺ (s − s*).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "control/servo_scene.h"
#include "control/visp_oracle.h"
#include "viscon/control/correction_step.h"

namespace viscon {
namespace {

using namespace control_test;

std::array<double, 3> arr(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

struct Sample {
  Camera cam = trueCamera();
  PinholeModel ph = cam.toPinhole();
  CorrectionStep step = controllerStep(0, 7.0);
  KinematicsWorkspace ws{step.model()};
  JointVector q;
  Vec3 p;
  ImageCoords image;
  Vec2 error;  // desired − measured, image-plane metres
  Vec3 xc() const { return ph.R * p + ph.t; }
  // The desired image point as a camera-frame point at P̂'s depth.
  Vec3 desiredC() const {
    const Vec2 d(image.xi + error.x(), image.xj + error.y());
    return ph.R * cam.unprojectAtDepth(d, cam.depth(p)) + ph.t;
  }
};

Sample draw(std::mt19937_64& rng) {
  Sample s;
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  std::uniform_real_distribution<double> px(-40, 40);
  s.q = startJoints();
  for (int i = 0; i < 3; ++i) s.q[i] += u(rng);
  s.p = s.step.model().pointPosition(s.q, pointInTool(), s.ws);
  s.image = s.cam.projectOrThrow(s.p);
  s.error = Vec2(px(rng), px(rng)) * s.cam.sensor().pixel_width;
  return s;
}

TEST(ControlVispCrossCheck, ImagePlaneCorrectionEqualsVpServoEyeToHand) {
  // eJe: a stage translating e along the camera's x and y axes, i.e. ⊥ K.
  std::mt19937_64 rng(11);
  double max_rel = 0;
  for (int n = 0; n < 500; ++n) {
    Sample s = draw(rng);
    const CorrectionResult r =
        s.step.compute(s.q, Vec2(s.image.xi, s.image.xj), Vec2(s.image.xi, s.image.xj) + s.error,
                       Vec3::Zero(), s.ws);
    const std::array<double, 3> v = vispEyeToHandVelocity(arr(s.xc()), arr(s.desiredC()), 2, 7.0);
    // Camera x = I, camera y = −J.
    const Vec3 visp_world = v[0] * s.cam.axisI() - v[1] * s.cam.axisJ();
    max_rel = std::max(max_rel, (r.correction - visp_world).norm() / visp_world.norm());
  }
  std::printf(
      "vpServo EYETOHAND_L_cVe_eJe vs CorrectionStep: max relative difference %.3g "
      "over 500 samples\n",
      max_rel);
  RecordProperty("visp_eye_to_hand_max_rel", std::to_string(max_rel));
  EXPECT_LT(max_rel, 1e-9);
}

TEST(ControlVispCrossCheck, FullTranslationServoGivesTheSameImageRate) {
  // With all three translations free, ViSP's minimum-norm velocity leaves the image plane,
  // but its first-order image motion is the same k e as the correction ⊥ K.
  std::mt19937_64 rng(12);
  double max_rel = 0;
  for (int n = 0; n < 500; ++n) {
    const Sample s = draw(rng);
    const std::array<double, 3> v = vispEyeToHandVelocity(arr(s.xc()), arr(s.desiredC()), 3, 7.0);
    const Vec3 world = s.ph.R.transpose() * Vec3(v[0], v[1], v[2]);
    const Vec2 rate = s.cam.imageJacobian(s.p) * world;
    max_rel = std::max(max_rel, (rate - 7.0 * s.error).norm() / (7.0 * s.error.norm()));
  }
  std::printf("vpServo (3 translations): image rate vs k e, max relative difference %.3g\n",
              max_rel);
  EXPECT_LT(max_rel, 1e-9);
}

}  // namespace
}  // namespace viscon
