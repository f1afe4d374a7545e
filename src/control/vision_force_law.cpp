#include "viscon/control/vision_force_law.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

bool VisionForceOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!nominal.allFinite()) return fail("VisionForceOptions.nominal: expected finite m/s");
  if (!std::isfinite(desired_force) || !(desired_force > 0))
    return fail("VisionForceOptions.desired_force: expected a finite number > 0 (N)");
  if (!std::isfinite(force_gain) || !(force_gain > 0))
    return fail("VisionForceOptions.force_gain: expected a finite number > 0 ((m/s)/N)");
  if (!std::isfinite(fade_px) || !(fade_px > 0))
    return fail("VisionForceOptions.fade_px: expected a finite number > 0 (px)");
  if (!std::isfinite(converged_px) || !(converged_px > 0))
    return fail("VisionForceOptions.converged_px: expected a finite number > 0 (px)");
  if (converged_frames < 1) return fail("VisionForceOptions.converged_frames: expected >= 1");
  if (!std::isfinite(min_view_angle) || !(min_view_angle > 0) || !(min_view_angle < 1.5))
    return fail("VisionForceOptions.min_view_angle: expected a number in (0, 1.5) rad");
  return true;
}

VisionForceLaw::VisionForceLaw(CorrectionStep step, const ContactPlane& plane, const Vec2& goal_uv,
                               const VisionForceOptions& options)
    : step_(std::move(step)), ws_(step_.model()), plane_(plane), options_(options) {
  plane_.validate();
  requireFinite(goal_uv, "VisionForceLaw goal_uv");
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
  goal_xy_ = step_.camera().fromPixel(goal_uv);
}

Vec3 VisionForceLaw::lift(const Vec3& v, const Vec3& ray) const {
  // v + μ r̂ with n·(v + μ r̂) = 0: the same image motion (r̂ does not move the image),
  // now tangent to the plane.
  return v - (plane_.normal.dot(v) / plane_.normal.dot(ray)) * ray;
}

double VisionForceLaw::viewSine(const PointEstimate& est) const {
  // For P̂ on the plane this is |n·r̂|; it uses the camera centre's distance from the plane
  // so that the model's error in P̂ (centimetres) does not mask a camera on the plane.
  const Vec3& c = step_.camera().centre();
  return std::abs(plane_.signedDistance(c)) / (est.point - c).norm();
}

double VisionForceLaw::viewSine(const JointVector& q) {
  return viewSine(step_.estimate(q, ws_));
}

LawCommand VisionForceLaw::command(const ServoInput& input) {
  LawCommand cmd;
  const PointEstimate est = step_.estimate(input.q, ws_);
  if (!est.ok() || (!input.image.valid && input.image.frame >= 0)) {
    cmd.status = LawStatus::kNoImage;
    return cmd;
  }
  const Camera& cam = step_.camera();
  const Vec3& n = plane_.normal;
  const Vec3 ray = (est.point - cam.centre()).normalized();
  if (viewSine(est) < std::sin(options_.min_view_angle) ||
      std::abs(n.dot(ray)) < 0.5 * std::sin(options_.min_view_angle)) {
    // The plane (nearly) contains the viewing ray: it passes through the camera centre,
    // and the image distance no longer determines the position on the plane.
    cmd.status = LawStatus::kDegenerate;
    return cmd;
  }

  // Force law along the normal: approach at k_f f_d in free space, settle at f = f_d.
  Vec3 v = -n * (options_.force_gain * (options_.desired_force - input.contact.normal_force));

  Vec2 error = Vec2::Zero();
  Vec3 visual = Vec3::Zero();
  if (input.image.valid) {
    error = goal_xy_ - cam.fromPixel(input.image.pixel);
    const double pw = cam.sensor().pixel_width;
    const double dist = error.norm();
    cmd.image_error_px = dist / pw;

    // Visual servo of |Ĝ' − P̂'|, lifted into the plane.
    visual = lift(cam.correction(est.projection.image, error, step_.options().gain), ray);
    v += visual;

    // Nominal, tangent to the plane, with its image-space part that would move P̂' away
    // from Ĝ' removed, faded out near the goal.
    Vec3 nominal = options_.nominal - n.dot(options_.nominal) * n;
    if (dist > 0) {
      const Vec2 towards = error / dist;
      const Vec2 image_rate = cam.imageJacobian(est.point) * nominal;
      const double radial = image_rate.dot(towards);
      if (radial < 0)
        nominal -= lift(cam.correction(est.projection.image, radial * towards, 1.0), ray);
    }
    v += std::min(1.0, cmd.image_error_px / options_.fade_px) * nominal;

    if (input.image.frame != last_frame_) {
      last_frame_ = input.image.frame;
      const bool close = cmd.image_error_px < options_.converged_px && input.contact.in_contact;
      converged_count_ = close ? converged_count_ + 1 : 0;
    }
  }
  cmd.step.ok = true;
  cmd.step.image_error = error;
  cmd.step.depth = cam.depth(est.point);
  step_.toJoints(est, v, cmd.step);
  cmd.step.correction = visual;
  cmd.qdot = cmd.step.qdot;
  if (converged_count_ >= options_.converged_frames) {
    cmd.status = LawStatus::kDone;
    cmd.qdot.setZero();
  }
  return cmd;
}

bool PlanarVisionForceOptions::isValid(std::string* why) const {
  const auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!(std::isfinite(gain) && gain > 0))
    return fail("PlanarVisionForceOptions.gain: expected a finite number > 0 (1/s)");
  if (!(std::isfinite(max_speed) && max_speed > 0))
    return fail("PlanarVisionForceOptions.max_speed: expected a finite number > 0");
  if (!(std::isfinite(push_speed) && push_speed >= 0))
    return fail("PlanarVisionForceOptions.push_speed: expected a finite number >= 0");
  if (!(tilt >= 0 && tilt < 0.5 * std::numbers::pi))
    return fail("PlanarVisionForceOptions.tilt: expected radians in [0, pi/2)");
  if (!(std::isfinite(tolerance) && tolerance >= 0))
    return fail("PlanarVisionForceOptions.tolerance: expected a finite number >= 0");
  return true;
}

PlanarVisionForceLaw::PlanarVisionForceLaw(const PlanarVisionForceOptions& options)
    : options_(options) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
}

PlanarVisionForceCommand PlanarVisionForceLaw::command(const Vec2& normal, double error,
                                                       double image_rate) const {
  PlanarVisionForceCommand c;
  const Vec2 t = rotateCcw90(normal);
  c.converged = std::abs(error) < options_.tolerance;
  if (!c.converged && std::abs(image_rate) > 1e-12)
    c.tangential =
        std::clamp(options_.gain * error / image_rate, -options_.max_speed, options_.max_speed);
  const double alpha = options_.tilt;
  const Vec2 push = -rotated(normal, c.tangential >= 0 ? -alpha : alpha);
  c.velocity = options_.push_speed * push + c.tangential * t;
  return c;
}

int PlanarVisionForceLaw::slideSense(double error, double image_rate) {
  const double s = error * image_rate;
  if (!std::isfinite(s)) return 0;
  return s > 0 ? 1 : (s < 0 ? -1 : 0);
}

bool PlanarVisionForceLaw::sticksAtOnce(double angle, double friction) {
  return angle >= 0.5 * std::numbers::pi - std::atan(friction);
}

}  // namespace viscon
