// The shared test scene of the control tests: a PUMA 560 with a 10 cm tool point, a fixed
// camera about a metre from the work area, helpers to place P̂ and to run laws.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "viscon/control/correction_step.h"
#include "viscon/control/perturbed_model.h"
#include "viscon/control/servo_law.h"
#include "viscon/control/servo_simulation.h"
#include "viscon/robot/puma560.h"

namespace viscon::control_test {

/// P̂: 10 cm along the tool (flange) z axis, metres.
inline Vec3 pointInTool() {
  return Vec3(0.0, 0.0, 0.1);
}

/// The true arm.
inline DhChain trueArm() {
  return puma560::model();
}

/// The true camera: 8 mm lens, 640×480 pixels of 10 µm, about 1 m from the work area,
/// looking down at it at ~35°. One pixel is ~1.2 mm at the work area.
inline Camera trueCamera() {
  return Camera::lookAt(Vec3(1.3, -0.7, 0.45), Vec3(0.65, -0.15, -0.05), Vec3::UnitZ(), 0.008,
                        Sensor::fromSize(0.0064, 0.0048, 640, 480));
}

/// A non-singular working configuration inside the limits (qn with q3 = −π):
/// P̂ ≈ (0.696, −0.150, −0.014).
inline JointVector startJoints() {
  JointVector q;
  q << 0, std::numbers::pi / 4, -std::numbers::pi, 0, std::numbers::pi / 4, 0;
  return q;
}

/// Joints that put P̂ of `arm` at `target` (position only), by damped Newton steps from
/// `q`; the test fails upstream if the residual stays large.
inline JointVector placePoint(const DhChain& arm, const Vec3& target, JointVector q,
                              double* residual = nullptr) {
  KinematicsWorkspace ws(arm);
  const DampedLeastSquares dls;
  for (int it = 0; it < 50; ++it) {
    const PointKinematics k = arm.pointKinematics(q, pointInTool(), ws);
    const Vec3 err = target - k.point;
    if (err.norm() < 1e-12) break;
    q += dls.solve(Mat36(k.jacobian.topRows<3>()), err).qdot;
  }
  if (residual) *residual = (arm.pointPosition(q, pointInTool(), ws) - target).norm();
  return q;
}

/// The controller's correction step with the model perturbed from `seed` (2 % links, 1°
/// offsets, camera 1 cm / 1°), or exact when seed is 0.
inline CorrectionStep controllerStep(std::uint64_t seed, double gain = 10.0) {
  CorrectionOptions opt;
  opt.gain = gain;
  if (seed == 0) return CorrectionStep(trueArm(), trueCamera(), pointInTool(), opt);
  const PerturbedModel m = perturbedModel(trueArm(), trueCamera(), PerturbationOptions{}, seed);
  return CorrectionStep(m.arm, m.camera, pointInTool(), opt);
}

/// Camera at 50 Hz delivering each frame one frame late, joint loop at 1 kHz, P̂'s image
/// rounded to whole pixels after 0.2 px of noise.
inline SimulationOptions trackingOptions() {
  SimulationOptions o;
  o.servo_rate = 1000;
  o.camera_rate = 50;
  o.latency_frames = 1;
  o.quantisation_px = 1.0;
  o.noise_px = 0.2;
  o.duration = 8.0;
  return o;
}

/// Max and RMS of a sequence.
struct Stats {
  double max = 0, rms = 0;
  int n = 0;
};
inline Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) {
    s.max = std::max(s.max, x);
    s.rms += x * x;
  }
  s.n = static_cast<int>(v.size());
  if (s.n > 0) s.rms = std::sqrt(s.rms / s.n);
  return s;
}

/// Unit vector along the ray from the true camera centre through x.
inline Vec3 rayThrough(const Vec3& x) {
  return (x - trueCamera().centre()).normalized();
}

}  // namespace viscon::control_test
