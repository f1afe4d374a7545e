// Goal-driven vision + force on a table (paper §5): from 50 random starts on the table,
// with a wrong model and nominal velocities that often point away from the goal, P̂
// converges to Ĝ; a table plane through the camera centre is reported as degenerate.
#include "viscon/control/vision_force_law.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "control/servo_scene.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

using namespace control_test;

const ContactPlane kTable{Vec3::UnitZ(), -0.15};  // table top at z = −0.15 m
const Vec3 kGoal(0.65, -0.15, -0.15);             // Ĝ on the table

/// The documented convergence tolerance: |P̂ − Ĝ| < 1.5 mm (0.3 px of image distance at
/// ~1 m, stretched by the 35° view of the table, plus the 0.1 mm force-law indentation).
constexpr double kTolerance = 1.5e-3;

SimulationOptions tableOptions() {
  SimulationOptions o = trackingOptions();
  o.quantisation_px = 0.1;  // sub-pixel marker centroid
  o.noise_px = 0.05;
  o.duration = 4.0;
  o.table = kTable;
  o.table_stiffness = 2e4;
  o.record_trace = false;
  return o;
}

TEST(VisionForceLaw, ConvergesToTheGoalFromFiftyStarts) {
  const DhChain arm = trueArm();
  const Camera cam = trueCamera();
  const Vec2 goal_uv = *cam.projectToPixel(kGoal);  // the camera's view of the goal mark
  double residual = 0;
  const JointVector q_goal = placePoint(arm, kGoal, startJoints(), &residual);
  ASSERT_LT(residual, 1e-9);

  std::mt19937_64 rng(2025);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi);
  std::uniform_real_distribution<double> radius(0.03, 0.12);
  int converged = 0, away = 0;
  double worst = 0, worst_time = 0;
  for (int n = 0; n < 50; ++n) {
    const double a = angle(rng), rr = radius(rng);
    const Vec3 start = kGoal + rr * Vec3(std::cos(a), std::sin(a), 0);
    const JointVector q0 = placePoint(arm, start, q_goal, &residual);
    ASSERT_LT(residual, 1e-9);
    VisionForceOptions opt;
    const double b = angle(rng);
    opt.nominal = 0.03 * Vec3(std::cos(b), std::sin(b), 0);
    if (opt.nominal.dot(kGoal - start) < 0) ++away;
    SimulationOptions so = tableOptions();
    so.seed = static_cast<std::uint64_t>(n + 1);
    const ServoSimulation sim(arm, cam, pointInTool(), so);
    VisionForceLaw law(controllerStep(static_cast<std::uint64_t>(n % 10 + 1)), kTable, goal_uv,
                       opt);
    const SimulationResult r = sim.run(law, q0);
    const double miss = (r.point - kGoal).norm();
    worst = std::max(worst, miss);
    worst_time = std::max(worst_time, r.time);
    if (r.status == SimulationStatus::kLawDone && miss < kTolerance) {
      ++converged;
    } else {
      ADD_FAILURE() << "start " << n << ": " << r.briefReport() << ", miss " << 1e3 * miss << " mm";
    }
  }
  std::printf(
      "vision+force: %d/50 converged (%d with the nominal pointing away), worst "
      "|P̂ − Ĝ| = %.3f mm, slowest %.2f s\n",
      converged, away, 1e3 * worst, worst_time);
  RecordProperty("converged", converged);
  RecordProperty("worst_mm", std::to_string(1e3 * worst));
  EXPECT_EQ(converged, 50);
  EXPECT_GE(away, 10);
}

TEST(VisionForceLaw, HoldsTheDesiredForce) {
  const Vec2 goal_uv = *trueCamera().projectToPixel(kGoal);
  const JointVector q0 = placePoint(trueArm(), kGoal + Vec3(0.08, 0.02, 0.0), startJoints());
  SimulationOptions so = tableOptions();
  so.record_trace = true;
  const ServoSimulation sim(trueArm(), trueCamera(), pointInTool(), so);
  VisionForceLaw law(controllerStep(3), kTable, goal_uv);
  const SimulationResult r = sim.run(law, q0);
  ASSERT_EQ(r.status, SimulationStatus::kLawDone);
  // After the first 0.2 s the force stays near f_d = 2 N; P̂ never lifts off.
  double fmin = 1e9, fmax = 0;
  for (const TraceSample& t : r.trace)
    if (t.time > 0.2) {
      fmin = std::min(fmin, t.normal_force);
      fmax = std::max(fmax, t.normal_force);
    }
  std::printf("contact force after 0.2 s: %.3f .. %.3f N\n", fmin, fmax);
  EXPECT_GT(fmin, 1.0);
  EXPECT_LT(fmax, 3.0);
  EXPECT_NEAR(r.trace.back().normal_force, 2.0, 0.3);
}

TEST(VisionForceLaw, PlaneThroughTheCameraCentreIsDegenerate) {
  // A camera on the table plane, looking across it: every viewing ray of a table point
  // lies in the table, so image distance cannot locate P̂ on it.
  const Camera flat =
      Camera::lookAt(Vec3(1.3, -0.7, kTable.offset), Vec3(0.65, -0.15, kTable.offset),
                     Vec3::UnitZ(), 0.008, trueCamera().sensor());
  const DhChain arm = trueArm();
  const JointVector q0 = placePoint(arm, kGoal + Vec3(0.05, 0.0, 0.0), startJoints());
  const PerturbedModel model = perturbedModel(arm, flat, {}, 2);
  VisionForceLaw law(CorrectionStep(model.arm, model.camera, pointInTool()), kTable,
                     *flat.projectToPixel(kGoal));
  EXPECT_LT(law.viewSine(q0), std::sin(VisionForceOptions{}.min_view_angle));
  SimulationOptions so = tableOptions();
  const ServoSimulation sim(arm, flat, pointInTool(), so);
  const SimulationResult r = sim.run(law, q0);
  EXPECT_EQ(r.status, SimulationStatus::kDegenerate) << r.briefReport();
  EXPECT_EQ(r.ticks, 0);
  // The table camera of the other tests is far from degenerate.
  VisionForceLaw good(controllerStep(2), kTable, *trueCamera().projectToPixel(kGoal));
  EXPECT_GT(good.viewSine(q0), 0.5);
}

TEST(VisionForceLaw, InvalidOptionsThrow) {
  VisionForceOptions bad;
  bad.desired_force = 0;
  EXPECT_THROW(VisionForceLaw(controllerStep(0), kTable, Vec2(320, 240), bad), InputError);
  EXPECT_THROW(VisionForceLaw(controllerStep(0), ContactPlane{Vec3(0, 0, 2), 0}, Vec2(320, 240)),
               InputError);
}

}  // namespace
}  // namespace viscon
