#include "viscon/control/servo_simulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/robot/kinematics_workspace.h"

namespace viscon {

bool SimulationOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(servo_rate) || !(servo_rate > 0))
    return fail("SimulationOptions.servo_rate: expected a finite number > 0 (Hz)");
  if (!std::isfinite(camera_rate) || !(camera_rate > 0) || camera_rate > servo_rate)
    return fail("SimulationOptions.camera_rate: expected a number in (0, servo_rate] (Hz)");
  if (latency_frames < 0 || latency_frames > 16)
    return fail("SimulationOptions.latency_frames: expected 0..16 frames");
  if (!std::isfinite(quantisation_px) || quantisation_px < 0)
    return fail("SimulationOptions.quantisation_px: expected a finite number >= 0 (px)");
  if (!std::isfinite(noise_px) || noise_px < 0)
    return fail("SimulationOptions.noise_px: expected a finite number >= 0 (px)");
  if (!std::isfinite(duration) || !(duration > 0))
    return fail("SimulationOptions.duration: expected a finite number > 0 (s)");
  // The loop keeps one trace sample per tick: bound the tick count, not only each factor.
  if (duration * servo_rate > 1e7)
    return fail("SimulationOptions.duration: duration x servo_rate exceeds 1e7 servo ticks");
  if (!std::isfinite(table_stiffness) || !(table_stiffness > 0))
    return fail("SimulationOptions.table_stiffness: expected a finite number > 0 (N/m)");
  return true;
}

std::string_view toString(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::kLawDone:
      return "law done";
    case SimulationStatus::kTimeLimit:
      return "time limit";
    case SimulationStatus::kJointLimit:
      return "joint limit";
    case SimulationStatus::kNoImage:
      return "no image";
    case SimulationStatus::kDegenerate:
      return "degenerate";
  }
  return "unknown";
}

std::string SimulationResult::briefReport() const {
  char buf[256];
  std::snprintf(
      buf, sizeof buf, "%s after %.4f s (%ld ticks, %ld frames); P̂ = (%.5f, %.5f, %.5f) m",
      std::string(toString(status)).c_str(), time, ticks, frames, point.x(), point.y(), point.z());
  return buf;
}

ServoSimulation::ServoSimulation(DhChain arm, Camera camera, const Vec3& point_in_tool,
                                 const SimulationOptions& options)
    : arm_(std::move(arm)), camera_(std::move(camera)), point_(point_in_tool), options_(options) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
  requireFinite(point_in_tool, "ServoSimulation point_in_tool");
  if (options_.table) options_.table->validate();
}

Vec3 ServoSimulation::truePoint(const JointVector& q) const {
  KinematicsWorkspace ws(arm_);
  return arm_.pointPosition(q, point_, ws);
}

ImageMeasurement& FrameQueue::expose(const JointVector& q) {
  VISCON_CHECK(count_ < ring_.size(), "FrameQueue: more than 18 frames in flight");
  Pending& f = ring_[(head_ + count_) % ring_.size()];
  f = Pending{};
  f.available = static_cast<double>(exposed_) * period_ + latency_;
  f.measurement.capture_time = static_cast<double>(exposed_) * period_;
  f.measurement.q_at_capture = q;
  f.measurement.frame = exposed_;
  ++count_;
  ++exposed_;
  return f.measurement;
}

int FrameQueue::deliver(double t, ImageMeasurement& latest) {
  int arrived = 0;
  while (count_ > 0 && ring_[head_].available <= t + 1e-12) {
    latest = ring_[head_].measurement;
    head_ = (head_ + 1) % ring_.size();
    --count_;
    ++arrived;
  }
  return arrived;
}

bool recordServoTick(SimulationResult& result, bool record_trace, long tick, double t,
                     const JointVector& q, const Vec3& point, const Projection& image,
                     double normal_force, const LawCommand& cmd, bool out_of_time) {
  result.max_damping = std::max(result.max_damping, cmd.step.damping);
  if (record_trace) {
    TraceSample s;
    s.time = t;
    s.q = q;
    s.point = point;
    s.image = image;
    s.normal_force = normal_force;
    s.image_error_px = cmd.image_error_px;
    s.damping = cmd.step.damping;
    result.trace.push_back(s);
  }
  result.time = t;
  result.ticks = tick;
  result.q = q;
  result.point = point;
  if (out_of_time) return true;
  if (cmd.status == LawStatus::kRunning) return false;
  result.status = cmd.status == LawStatus::kDone      ? SimulationStatus::kLawDone
                  : cmd.status == LawStatus::kNoImage ? SimulationStatus::kNoImage
                                                      : SimulationStatus::kDegenerate;
  return true;
}

SimulationResult ServoSimulation::run(ServoLaw& law, const JointVector& q0) const {
  arm_.limits().check(q0, "ServoSimulation::run q0");
  KinematicsWorkspace ws(arm_);
  std::mt19937_64 rng(options_.seed);
  std::normal_distribution<double> noise(0.0, 1.0);

  const double dt = 1.0 / options_.servo_rate;
  const double frame_period = 1.0 / options_.camera_rate;
  const double latency = options_.latency_frames * frame_period;
  const long max_ticks = static_cast<long>(std::ceil(options_.duration / dt - 1e-9));

  FrameQueue frames(frame_period, latency);
  SimulationResult result;
  if (options_.record_trace) result.trace.reserve(static_cast<std::size_t>(max_ticks) + 1);
  ServoInput input;
  JointVector q = q0;
  result.status = SimulationStatus::kTimeLimit;

  for (long tick = 0;; ++tick) {
    const double t = tick * dt;
    const Vec3 p = arm_.pointPosition(q, point_, ws);
    const Projection image = camera_.project(p);

    // Camera: expose on schedule, deliver latency later.
    if (frames.due(t)) {
      ImageMeasurement& m = frames.expose(q);
      const Vec2 xy(image.image.xi, image.image.xj);
      if (image.ok() && camera_.onSensor(xy)) {
        Vec2 uv = camera_.toPixel(xy);
        if (options_.noise_px > 0) {
          // One draw per statement (argument order is unspecified; GCC's v, u kept).
          const double dv = noise(rng);
          const double du = noise(rng);
          uv += options_.noise_px * Vec2(du, dv);
        }
        if (options_.quantisation_px > 0)
          uv = (uv / options_.quantisation_px).array().round() * options_.quantisation_px;
        m.valid = true;
        m.pixel = uv;
      }
    }
    result.frames += frames.deliver(t, input.image);

    // Contact: a stiff frictionless table.
    double force = 0;
    if (options_.table) {
      const double penetration = -options_.table->signedDistance(p);
      if (penetration > 0) force = options_.table_stiffness * penetration;
    }
    input.time = t;
    input.q = q;
    input.contact.in_contact = force > 0;
    input.contact.normal_force = force;

    const bool out_of_time = tick >= max_ticks;
    const LawCommand cmd = out_of_time ? LawCommand{} : law.command(input);
    if (recordServoTick(result, options_.record_trace, tick, t, q, p, image, force, cmd,
                        out_of_time))
      break;

    // Zero-order hold: q̇ is constant over the tick, so this Euler step is exact.
    const JointVector next = q + dt * cmd.qdot;
    const int violated = arm_.limits().firstViolation(next);
    if (violated >= 0) {
      result.status = SimulationStatus::kJointLimit;
      result.joint = violated;
      result.q = arm_.limits().clamp(next);
      result.point = arm_.pointPosition(result.q, point_, ws);
      result.time = t + dt;
      result.ticks = tick + 1;
      break;
    }
    q = next;
  }
  return result;
}

}  // namespace viscon
