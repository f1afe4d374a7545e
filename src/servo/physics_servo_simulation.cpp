#include "viscon/servo/physics_servo_simulation.h"

#include <array>
#include <chrono>
#include <cmath>
#include <utility>

#include "viscon/common/error.h"
#include "viscon/physics/mujoco_simulation.h"

namespace viscon {

bool PhysicsServoOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(servo_rate) || !(servo_rate > 0))
    return fail("PhysicsServoOptions.servo_rate: expected a finite number > 0 (Hz)");
  if (!std::isfinite(camera_rate) || !(camera_rate > 0) || camera_rate > servo_rate)
    return fail("PhysicsServoOptions.camera_rate: expected a number in (0, servo_rate] (Hz)");
  if (latency_frames < 0 || latency_frames > 16)
    return fail("PhysicsServoOptions.latency_frames: expected 0..16 frames");
  if (!std::isfinite(duration) || !(duration > 0))
    return fail("PhysicsServoOptions.duration: expected a finite number > 0 (s)");
  // The loop keeps one trace sample per tick: bound the tick count, not only each factor.
  if (duration * servo_rate > 1e7)
    return fail("PhysicsServoOptions.duration: duration x servo_rate exceeds 1e7 servo ticks");
  if (!std::isfinite(marker_search_px) || marker_search_px < 0)
    return fail("PhysicsServoOptions.marker_search_px: expected a finite number >= 0 (px)");
  const double steps = 1.0 / (servo_rate * world.timestep);
  if (!(steps >= 0.999) || std::abs(steps - std::round(steps)) > 1e-6)
    return fail(
        "PhysicsServoOptions.servo_rate: the servo period must be a whole number of "
        "MuJoCo steps (world.timestep)");
  return marker.isValid(why);
}

PhysicsServoSimulation::PhysicsServoSimulation(DhChain arm, Camera camera,
                                               const PhysicsServoOptions& options)
    : arm_(std::move(arm)), camera_(std::move(camera)), options_(options) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
  world_ = std::make_unique<physics::PumaWorld>(arm_, camera_, options_.world);
  frame_ = std::make_unique<physics::Frame>();
}

PhysicsServoSimulation::~PhysicsServoSimulation() = default;

const physics::Frame& PhysicsServoSimulation::look(const JointVector& q0) {
  arm_.limits().check(q0, "PhysicsServoSimulation start joints");
  world_->reset(q0);
  world_->render(*frame_);
  return *frame_;
}

namespace {

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

SimulationResult PhysicsServoSimulation::run(ServoLaw& law, const JointVector& q0) {
  arm_.limits().check(q0, "PhysicsServoSimulation::run q0");
  physics::PumaWorld& world = *world_;
  world.reset(q0);
  stats_ = VisionRunStats{};
  double extraction_ss = 0;

  const double dt = 1.0 / options_.servo_rate;
  const int substeps = static_cast<int>(std::lround(dt / options_.world.timestep));
  const double frame_period = 1.0 / options_.camera_rate;
  const double latency = options_.latency_frames * frame_period;
  const long max_ticks = static_cast<long>(std::ceil(options_.duration / dt - 1e-9));

  FrameQueue frames(frame_period, latency);
  bool have_last = false;
  Vec2 last_seen = Vec2::Zero();

  SimulationResult result;
  if (options_.record_trace) result.trace.reserve(static_cast<std::size_t>(max_ticks) + 1);
  ServoInput input;
  JointVector q_ref = q0;
  result.status = SimulationStatus::kTimeLimit;

  for (long tick = 0;; ++tick) {
    const double t = tick * dt;
    world.simulation().forward();  // positions, contacts and forces of the current state
    const JointVector q = world.joints();
    const Vec3 p = world.truePoint();
    const Projection image = camera_.project(p);

    if (frames.due(t)) {
      const auto t0 = std::chrono::steady_clock::now();
      world.render(*frame_);
      const auto t1 = std::chrono::steady_clock::now();
      const vision::ImageView view{frame_->width, frame_->height, frame_->rgb.data()};
      vision::MarkerOptions mo = options_.marker;
      vision::MarkerResult marker;
      if (have_last && options_.marker_search_px > 0) {
        mo.predicted = last_seen;
        mo.search_radius_px = options_.marker_search_px;
        marker = vision::extractMarker(view, mo);
      }
      if (!marker.ok()) {
        mo.predicted.reset();
        mo.search_radius_px = 0;
        marker = vision::extractMarker(view, mo);
      }
      const auto t2 = std::chrono::steady_clock::now();
      stats_.render_seconds += seconds(t0, t1);
      stats_.extract_seconds += seconds(t1, t2);
      ++stats_.rendered;

      ImageMeasurement& measurement = frames.expose(q);
      RenderedFrame event;
      event.index = measurement.frame;
      event.time = t;
      event.frame = frame_.get();
      event.marker = marker;
      if (image.ok()) event.true_pixel = camera_.toPixel(Vec2(image.image.xi, image.image.xj));
      if (marker.ok()) {
        measurement.valid = true;
        measurement.pixel = marker.centroid;
        last_seen = marker.centroid;
        have_last = true;
        if (image.ok()) {
          const double e = (marker.centroid - event.true_pixel).norm();
          stats_.extraction_max_px = std::max(stats_.extraction_max_px, e);
          extraction_ss += e * e;
        }
      } else {
        ++stats_.marker_lost;
        have_last = false;
      }
      if (options_.on_frame) options_.on_frame(event);
    }
    result.frames += frames.deliver(t, input.image);

    const physics::TipContact contact = world.contact();
    input.time = t;
    input.q = q;
    input.contact.in_contact = contact.in_contact;
    input.contact.normal_force = contact.normal_force;

    const bool out_of_time = tick >= max_ticks;
    LawCommand cmd = out_of_time ? LawCommand{} : law.command(input);
    if (!cmd.qdot.allFinite()) {
      // A law must never command a NaN; treat it as a stop rather than drive MuJoCo with it.
      cmd.qdot.setZero();
      cmd.status = LawStatus::kNoImage;
    }
    if (recordServoTick(result, options_.record_trace, tick, t, q, p, image,
                        contact.normal_force, cmd, out_of_time))
      break;

    const JointVector next = q_ref + dt * cmd.qdot;
    const int violated = arm_.limits().firstViolation(next);
    if (violated >= 0) {
      result.status = SimulationStatus::kJointLimit;
      result.joint = violated;
      break;
    }
    // The servo target moves with q̇ through the tick (zero-order hold of the command).
    for (int k = 1; k <= substeps; ++k) {
      world.command(q_ref + (static_cast<double>(k) / substeps) * dt * cmd.qdot, cmd.qdot);
      world.step(1);
    }
    q_ref = next;
  }
  if (stats_.rendered - stats_.marker_lost > 0)
    stats_.extraction_rms_px =
        std::sqrt(extraction_ss / static_cast<double>(stats_.rendered - stats_.marker_lost));
  return result;
}

}  // namespace viscon
