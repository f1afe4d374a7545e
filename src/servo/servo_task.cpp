#include "viscon/servo/servo_task.h"

#include <cmath>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

std::string_view toString(ServoLawKind kind) {
  switch (kind) {
    case ServoLawKind::kTypeOne:
      return "type1";
    case ServoLawKind::kTypeTwo:
      return "type2";
    case ServoLawKind::kGuardedStop:
      return "guarded_stop";
    case ServoLawKind::kVisionForce:
      return "vision_force";
  }
  return "unknown";
}

std::string_view toString(ServoWorld world) {
  return world == ServoWorld::kPhysics ? "physics" : "kinematic";
}

std::string_view toString(ServoOutcome outcome) {
  switch (outcome) {
    case ServoOutcome::kSuccess:
      return "success";
    case ServoOutcome::kFailed:
      return "failed";
    case ServoOutcome::kNoImage:
      return "no image";
    case ServoOutcome::kDegenerate:
      return "degenerate";
    case ServoOutcome::kUnreachable:
      return "unreachable";
    case ServoOutcome::kTimeLimit:
      return "time limit";
  }
  return "unknown";
}

namespace {

// Lengths and speeds of a task stay within the work cell's scale, so that no reach test,
// image or message computes with an infinity.
constexpr double kMaxLength = 100.0;  // metres (m/s for speeds)

void requireWithin(double v, std::string_view what) {
  requireFinite(v, what);
  if (std::abs(v) > kMaxLength)
    throw InputError(std::string(what) + ": got " + format(v) +
                     "; expected a magnitude of at most 100 (metres, or m/s)");
}

void requireWithin(const Vec3& v, std::string_view what) {
  requireFinite(v, what);
  if (!(v.cwiseAbs().maxCoeff() <= kMaxLength))
    throw InputError(std::string(what) + ": got " + format(v) +
                     "; expected coordinates of magnitude at most 100 (metres)");
}

}  // namespace

void ServoTask::validate() const {
  requireWithin(point_in_tool, "task tool.point");
  requirePositive(marker_radius, "task tool.marker_radius");
  requireWithin(marker_radius, "task tool.marker_radius");
  cell.validate();
  requireWithin(speed, "task motion.speed");
  requireWithin(tau_end, "task motion.tau_end");
  requirePositive(travel, "task motion.travel");
  requireWithin(travel, "task motion.travel");
  requireWithin(velocity, "task motion.velocity");
  requirePositive(nominal_speed, "task motion.nominal_speed");
  requireWithin(nominal_speed, "task motion.nominal_speed");
  if (starts < 1 || starts > 10000) throw InputError("task motion.starts: expected 1..10000");
  requirePositive(start_radius_min, "task motion.start_radius[0]");
  if (!(start_radius_max >= start_radius_min) || !std::isfinite(start_radius_max))
    throw InputError("task motion.start_radius: expected [min, max] with 0 < min <= max");
  requirePositive(desired_force, "task motion.desired_force");
  requirePositive(converged_px, "task motion.converged_px");
  requirePositive(tolerance, "task motion.tolerance");
  std::string why;
  if (!model_error.isValid(&why)) throw InputError("task model_error: " + why);
  if (!std::isfinite(gain) || gain < 0) throw InputError("task servo.gain: expected a number >= 0");
  requirePositive(servo_rate, "task servo.rate");
  requirePositive(camera_rate, "task servo.camera_rate");
  if (camera_rate > servo_rate)
    throw InputError("task servo.camera_rate: must not exceed servo.rate");
  if (latency_frames < 0 || latency_frames > 16)
    throw InputError("task servo.latency_frames: expected 0..16");
  requirePositive(duration, "task servo.duration");
  if (servo_rate > kMaxServoRate)
    throw InputError("task servo.rate: got " + format(servo_rate) +
                     " Hz; expected at most 100000 Hz");
  if (duration * servo_rate > kMaxServoTicks)
    throw InputError("task servo.duration: " + format(duration) + " s at servo.rate " +
                     format(servo_rate) + " Hz is " + format(duration * servo_rate) +
                     " servo ticks; expected at most 2000000 (e.g. 2000 s at 1 kHz)");
  if (!std::isfinite(noise_px) || noise_px < 0)
    throw InputError("task servo.noise_px: expected >= 0");
  if (!std::isfinite(quantisation_px) || quantisation_px < 0)
    throw InputError("task servo.quantisation_px: expected >= 0");
  requireFiniteJoints(start.seed_joints, "task start.seed_joints");
  if (start.joints) requireFiniteJoints(*start.joints, "task start.joints");
  if (start.point) requireWithin(*start.point, "task start.point");
  requireWithin(start.tau, "task start.on_surface.tau");
  requireWithin(start.standoff, "task start.on_surface.standoff");
  requireWithin(start.shift, "task start.on_surface.shift");
  requireWithin(start_radius_max, "task motion.start_radius[1]");
  requireWithin(camera.centre(), "task camera.center");
  if (law != ServoLawKind::kVisionForce && !cell.edge(feature))
    throw InputError("task feature: unknown edge '" + feature +
                     "' (expected block_px, block_nx, block_py, block_ny, hole_px, hole_nx, "
                     "hole_py or hole_ny)");
}

}  // namespace viscon
