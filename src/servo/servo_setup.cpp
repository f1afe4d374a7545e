// A servo task's set-up: the true arm and the controller's model, the feature and the start,
// the table plane with the true goal Ĝ, the start joints and the physics world.
#include <cmath>

#include "servo_run.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/robot/damped_least_squares.h"
#include "viscon/surfaces/segment_feature.h"

namespace viscon::servo_detail {

PhysicsServoOptions physicsServoOptions(const ServoTask& task) {
  physics::PumaWorldOptions w;
  w.cell = task.cell;
  w.point_in_tool = task.point_in_tool;
  w.marker_radius = task.marker_radius;
  w.width = task.camera.sensor().pixels_u;
  w.height = task.camera.sensor().pixels_v;
  PhysicsServoOptions o;
  o.servo_rate = task.servo_rate;
  o.camera_rate = task.camera_rate;
  o.latency_frames = task.latency_frames;
  o.duration = task.duration;
  o.world = w;
  return o;
}

std::optional<JointVector> solvePoint(const DhChain& arm, const Vec3& point_in_tool,
                                      const Vec3& target, JointVector q, double* residual) {
  KinematicsWorkspace ws(arm);
  DlsOptions o;
  const DampedLeastSquares dls(o);
  double err = 0;
  for (int it = 0; it < 200; ++it) {
    const PointKinematics k = arm.pointKinematics(q, point_in_tool, ws);
    Vec3 e = target - k.point;
    err = e.norm();
    if (err < 1e-10) break;
    if (err > 0.05) e *= 0.05 / err;  // small steps keep Newton in one branch
    q += dls.solve(Mat36(k.jacobian.topRows<3>()), e).qdot;
  }
  err = (arm.pointPosition(q, point_in_tool, ws) - target).norm();
  if (residual) *residual = err;
  if (!(err < 1e-6) || !arm.limits().contains(q)) return std::nullopt;
  return q;
}

ServoReport failed(ServoReport r, ServoOutcome outcome, std::string message) {
  r.outcome = outcome;
  r.message = std::move(message);
  return r;
}

PerturbedModel controllerModel(const ServoTask& task, const DhChain& arm, std::uint64_t seed) {
  return seed == 0 ? PerturbedModel{arm, task.camera}
                   : perturbedModel(arm, task.camera, task.model_error, seed);
}

ServoSetup::ServoSetup(const ServoTask& task) : model(controllerModel(task, arm, task.model_seed)) {}

bool TaskRun::setUp() {
  Vec3 start_point = Vec3::Zero();
  bool have_point = false;
  if (!setUpFeature(start_point, have_point)) return false;
  setUpPlane();
  if (!setUpJoints(start_point, have_point)) return false;
  KinematicsWorkspace ws(su_.arm), wm(su_.model.arm);
  report_.model_error_mm = 1e3 * (su_.arm.pointPosition(su_.q0, task_.point_in_tool, ws) -
                                  su_.model.arm.pointPosition(su_.q0, task_.point_in_tool, wm))
                                     .norm();
  startWorld();
  return true;
}

// The feature (every law but vision + force), which must be in view, and the true start
// point when the task gives one.
bool TaskRun::setUpFeature(Vec3& start_point, bool& have_point) {
  if (task_.law != ServoLawKind::kVisionForce) {
    su_.edge = task_.cell.edge(task_.feature);
    for (const Vec3& x : {su_.edge->from, su_.edge->to})
      if (!cam_.inFieldOfView(x)) {
        report_ = failed(report_, ServoOutcome::kNoImage,
                         "feature '" + task_.feature + "' end " + format(x) + " is " +
                             (cam_.depth(x) > 0 ? "out of the camera's view" : "behind the camera"));
        return false;
      }
    su_.truth.emplace(cam_, SegmentFeature(su_.edge->from, su_.edge->to));
    if (task_.start.on_surface) {
      const Vec3 x = su_.truth->featurePoint(task_.start.tau);
      start_point =
          x + task_.start.standoff * (cam_.centre() - x).normalized() + task_.start.shift;
      have_point = true;
    }
  }
  if (task_.start.point) start_point = *task_.start.point, have_point = true;
  return true;
}

// P̂'s plane on the table, and Ĝ: where the ray through the goal mark meets it.
void TaskRun::setUpPlane() {
  su_.plane = ContactPlane{Vec3::UnitZ(), task_.cell.table_top + task_.marker_radius};
  const Vec3 m = task_.cell.goalMark(), c = cam_.centre();
  const double denom = m.z() - c.z();
  if (std::abs(denom) > 1e-12) su_.goal_true = c + (su_.plane.offset - c.z()) / denom * (m - c);
}

// The start joints: given, solved for the start point, or (vision + force) the seed joints.
bool TaskRun::setUpJoints(const Vec3& start_point, bool have_point) {
  if (task_.start.joints) {
    su_.q0 = *task_.start.joints;
    if (!su_.arm.limits().contains(su_.q0)) {
      report_ = failed(report_, ServoOutcome::kUnreachable,
                       "start.joints: joint " +
                           std::to_string(su_.arm.limits().firstViolation(su_.q0) + 1) +
                           " is outside its limits");
      return false;
    }
  } else if (have_point) {
    double residual = 0;
    const auto q =
        solvePoint(su_.arm, task_.point_in_tool, start_point, task_.start.seed_joints, &residual);
    if (!q) {
      report_ = failed(report_, ServoOutcome::kUnreachable,
                       "the start point " + format(start_point) + " is out of the arm's reach " +
                           "or joint limits (closest " + format(1e3 * residual) + " mm away)");
      return false;
    }
    su_.q0 = *q;
  } else if (task_.law == ServoLawKind::kVisionForce) {
    su_.q0 = task_.start.seed_joints;
  } else {
    throw InputError("task start: expected joints, point or on_surface");
  }
  return true;
}

// The physics world (its first frames are the observation's).
void TaskRun::startWorld() {
  if (options_.world != ServoWorld::kPhysics) return;
  std::string why;
  if (!physics::offscreenAvailable(&why))
    throw InputError("the physics world needs offscreen rendering: " + why +
                     " (use --world kinematic)");
  psim_ = std::make_unique<PhysicsServoSimulation>(su_.arm, cam_, physicsServoOptions(task_));
}

}  // namespace viscon::servo_detail
