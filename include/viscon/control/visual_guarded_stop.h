// A guarded motion terminated by a visual event: P̂ meeting a visual constraint surface
// (paper §4).
#pragma once

#include <optional>

#include "viscon/control/servo_law.h"
#include "viscon/surfaces/visual_surface.h"

namespace viscon {

/// Where the guarded motion met the surface, localised between two camera frames.
struct VisualCrossing {
  double time = 0;                      ///< interpolated exposure time of the crossing, seconds
  JointVector q = JointVector::Zero();  ///< interpolated joint angles at the crossing
  double fraction = 0;        ///< s in [0, 1] between the two frames: w0 + s (w1 − w0) = 0
  double witness_before = 0;  ///< witness of the frame before (image-plane metres)
  double witness_after = 0;   ///< witness of the frame after
  double tau = 0;             ///< generating line of the crossing (witness tau)
  long frame = -1;            ///< the frame that showed the crossing
};

/// Visual guarded stop (paper §4; DESIGN §4): move P̂ at the nominal velocity v*
/// (q̇ = J_m⁺ v*, no correction) until it meets S. Each new frame gives the witness
///   w_k = VisualSurface::witness(R_k).value,
/// R_k the point of the observing camera's ray through the measured image at the model's
/// depth (the value depends only on the image; the depth only decides λ). The event fires
/// on a sign change of w between frames k−1 and k where frame k is on the surface side
/// (τ and λ in range). The crossing is localised by linear interpolation,
///   s = w_{k−1} / (w_{k−1} − w_k),  q* = q_{k−1} + s (q_k − q_{k−1}),
/// with the joint readings at the two exposure times, so latency does not bias it.
class VisualGuardedStop final : public ServoLaw {
 public:
  /// `velocity`: v*, world m/s, non-zero and finite (InputError otherwise).
  VisualGuardedStop(CorrectionStep step, VisualSurface surface, const Vec3& velocity);

  LawCommand command(const ServoInput& input) override;

  /// The crossing, once the event has fired.
  const std::optional<VisualCrossing>& crossing() const { return crossing_; }

 private:
  CorrectionStep step_;
  KinematicsWorkspace ws_;
  VisualSurface surface_;
  Vec3 velocity_;
  std::optional<VisualCrossing> crossing_;
  bool have_previous_ = false;
  double previous_witness_ = 0;
  double previous_time_ = 0;
  JointVector previous_q_ = JointVector::Zero();
  long last_frame_ = -1;
};

}  // namespace viscon
