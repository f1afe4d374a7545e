// Goal-driven vision + force on a table (paper §5): from 50 random starts on the table,
// with a wrong model and nominal velocities that often point away from the goal, P̂
// converges to Ĝ; a table plane through the camera centre is reported as degenerate. The
// planar law (a robot sliding along contact edges, seen by a 1-D camera) against finite
// differences of the camera's image and the friction cone.
#include "viscon/control/vision_force_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "viscon/camera/camera2d.h"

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


// A 1-D camera 2 m above the ground looking down, and image coordinates by projection.
Camera2D planarCamera() {
  return Camera2D::fromCentre(Vec2(0.0, 2.0), Vec2(0.0, -1.0), 0.05, LineSensor::fromSize(0.04, 400));
}
double imageOf(const Camera2D& cam, const Vec2& p) {
  return cam.project(p).image.xi;
}

TEST(PlanarVisionForceLaw, SlideSenseDecreasesTheImageErrorAlongAnyLineInFront) {
  const Camera2D cam = planarCamera();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-1.0, 1.0), y(0.0, 1.5), angle(0.0, 2 * std::numbers::pi);
  int moves = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p(x(rng), y(rng)), t(std::cos(angle(rng)), std::sin(angle(rng)));
    const Vec2 unit = t.normalized();
    const double goal = imageOf(cam, Vec2(x(rng), y(rng)));
    const double error = goal - imageOf(cam, p);
    // The analytic image rate against a central difference of the projection.
    const double rate = (cam.imageJacobian(p) * unit)(0, 0);
    const double h = 1e-6;
    const double fd = (imageOf(cam, p + h * unit) - imageOf(cam, p - h * unit)) / (2 * h);
    ASSERT_NEAR(rate, fd, 1e-6 * std::abs(fd) + 1e-12);
    const int sense = PlanarVisionForceLaw::slideSense(error, rate);
    if (sense == 0) continue;
    ++moves;
    const double step = 1e-4 * std::min(1.0, std::abs(error / rate));
    EXPECT_LT(std::abs(goal - imageOf(cam, p + step * sense * unit)), std::abs(error)) << k;
    EXPECT_GT(std::abs(goal - imageOf(cam, p - step * sense * unit)), std::abs(error)) << k;
  }
  EXPECT_GT(moves, 1900);
  EXPECT_EQ(PlanarVisionForceLaw::slideSense(0.0, 1.0), 0);
  EXPECT_EQ(PlanarVisionForceLaw::slideSense(1.0, 0.0), 0);
  EXPECT_EQ(PlanarVisionForceLaw::slideSense(std::nan(""), 1.0), 0);
}

TEST(PlanarVisionForceLaw, CommandServoesTheErrorAndPushesIntoTheContact) {
  PlanarVisionForceOptions o;
  o.gain = 4.0;
  o.max_speed = 0.2;
  o.push_speed = 0.1;
  o.tilt = 0.1;
  o.tolerance = 1e-5;
  const PlanarVisionForceLaw law(o);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi), u(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const double a = angle(rng);
    const Vec2 n(std::cos(a), std::sin(a)), t(-n.y(), n.x());
    const double error = 1e-3 * u(rng), rate = 0.05 * u(rng);
    const PlanarVisionForceCommand c = law.command(n, error, rate);
    const bool converged = std::abs(error) < o.tolerance;
    EXPECT_EQ(c.converged, converged);
    const double expected =
        converged ? 0.0 : std::clamp(o.gain * error / rate, -o.max_speed, o.max_speed);
    EXPECT_NEAR(c.tangential, expected, 1e-15);
    // What is left is the push: |v_push| long, at the tilt from −n, turned toward the
    // sliding sense.
    const Vec2 push = c.velocity - c.tangential * t;
    EXPECT_NEAR(push.norm(), o.push_speed, 1e-15);
    EXPECT_NEAR(push.dot(-n), o.push_speed * std::cos(o.tilt), 1e-15);
    EXPECT_GT(push.dot(t) * (c.tangential >= 0 ? 1.0 : -1.0), 0.0);
  }
  // No image rate: no tangential command.
  EXPECT_EQ(law.command(Vec2(0, 1), 1e-3, 1e-13).tangential, 0.0);
}

TEST(PlanarVisionForceLaw, SticksAtOnceInsideTheFrictionCone) {
  // A command along the tangent t turned into the edge by α: (cos α) t + (sin α)(−n). It
  // slides iff its tangential part exceeds μ times its normal part (Coulomb).
  for (const double mu : {0.0, 0.2, 1.0, 3.0})
    for (int k = 0; k < 900; ++k) {
      const double alpha = (k + 0.5) * (0.5 * std::numbers::pi) / 900.0;
      const bool slides = std::cos(alpha) > mu * std::sin(alpha);
      EXPECT_EQ(PlanarVisionForceLaw::sticksAtOnce(alpha, mu), !slides) << mu << " " << alpha;
    }
}

TEST(PlanarVisionForceLaw, InvalidOptionsThrow) {
  PlanarVisionForceOptions o;
  o.gain = 0;
  EXPECT_THROW(PlanarVisionForceLaw{o}, InputError);
  o = {};
  o.tilt = 2.0;
  EXPECT_THROW(PlanarVisionForceLaw{o}, InputError);
  o = {};
  o.push_speed = -1;
  EXPECT_THROW(PlanarVisionForceLaw{o}, InputError);
}

}  // namespace
}  // namespace viscon
