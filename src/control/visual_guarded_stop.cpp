#include "viscon/control/visual_guarded_stop.h"

#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

VisualGuardedStop::VisualGuardedStop(CorrectionStep step, VisualSurface surface,
                                     const Vec3& velocity)
    : step_(std::move(step)),
      ws_(step_.model()),
      surface_(std::move(surface)),
      velocity_(velocity) {
  requireFinite(velocity, "VisualGuardedStop velocity");
  if (!(velocity.norm() > 0.0))
    throw InputError("VisualGuardedStop velocity: expected a non-zero vector (m/s)");
}

LawCommand VisualGuardedStop::command(const ServoInput& input) {
  LawCommand cmd;
  if (crossing_) {  // already stopped: hold still
    cmd.status = LawStatus::kDone;
    return cmd;
  }
  const PointEstimate est = step_.estimate(input.q, ws_);
  cmd.step = step_.correct(est, Vec2::Zero(), velocity_);
  cmd.qdot = cmd.step.qdot;
  if (!cmd.step.ok || (!input.image.valid && input.image.frame >= 0)) {
    cmd.status = LawStatus::kNoImage;
    cmd.qdot.setZero();
    return cmd;
  }
  if (!input.image.valid || input.image.frame == last_frame_) return cmd;
  last_frame_ = input.image.frame;

  // A point of the observing camera's ray through the measured image, at the model's
  // depth: the witness value depends on the image only, the depth decides λ.
  const Camera& seen = surface_.camera();
  const Vec2 xy = seen.fromPixel(input.image.pixel);
  const double depth = cmd.step.depth > 0 ? cmd.step.depth : seen.focalLength();
  const SideWitness w = surface_.witness(seen.unprojectAtDepth(xy, depth));
  if (!w.ok()) return cmd;
  if (have_previous_ && w.onSurfaceSide() &&
      ((previous_witness_ < 0) != (w.value < 0) || w.value == 0)) {
    VisualCrossing c;
    const double span = previous_witness_ - w.value;
    c.fraction = span != 0 ? previous_witness_ / span : 1.0;
    c.time = previous_time_ + c.fraction * (input.image.capture_time - previous_time_);
    c.q = previous_q_ + c.fraction * (input.image.q_at_capture - previous_q_);
    c.witness_before = previous_witness_;
    c.witness_after = w.value;
    c.tau = w.tau;
    c.frame = input.image.frame;
    crossing_ = c;
    cmd.status = LawStatus::kDone;
    cmd.qdot.setZero();
    return cmd;
  }
  have_previous_ = true;
  previous_witness_ = w.value;
  previous_time_ = input.image.capture_time;
  previous_q_ = input.image.q_at_capture;
  return cmd;
}

}  // namespace viscon
