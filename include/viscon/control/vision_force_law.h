// Goal-driven motion with vision and force on a plane (paper §5).
#pragma once

#include <string>

#include "viscon/control/contact_plane.h"
#include "viscon/control/servo_law.h"

namespace viscon {

/// Gains and thresholds of VisionForceLaw.
struct VisionForceOptions {
  Vec3 nominal = Vec3::Zero();    ///< planner's nominal velocity v* (world m/s); its part
                                  ///< normal to the plane is dropped
  double desired_force = 2.0;     ///< f_d, newtons (> 0): push into the plane this hard
  double force_gain = 0.005;      ///< k_f, (m/s)/N (> 0): v_n = k_f (f_d − f) into the plane
  double fade_px = 5.0;           ///< the nominal fades out linearly inside this image distance
  double converged_px = 0.3;      ///< done when |Ĝ' − P̂'| < this (pixels) ...
  int converged_frames = 5;       ///< ... for this many consecutive frames, in contact
  double min_view_angle = 0.035;  ///< rad; a smaller angle between the viewing ray and the
                                  ///< plane is the degenerate case (plane through c)

  bool isValid(std::string* why = nullptr) const;
};

/// Vision + force on a plane (paper §5; DESIGN §4). Contact with the plane is held by a
/// force law, while the image distance |Ĝ' − P̂'| is servoed down; with contact kept, P̂
/// then converges to Ĝ (the concentric-cone argument of §5). With n the plane normal,
/// r̂ the unit viewing ray from the camera centre to the model's P̂, f the sensed force:
///   v_n = −n k_f (f_d − f)                     force law (approach when f = 0)
///   c   = k J_v⁻¹ e,  e = Ĝ' − P̂'              correction ⊥ K (CorrectionStep)
///   v_c = c − (n·c)/(n·r̂) r̂                    the same image motion, lifted along the
///                                              viewing ray into the plane (a motion
///                                              along r̂ does not move the image)
///   v_t = fade · (v*_t − lift(J_v⁻¹ of the part of v*_t's image rate that moves P̂'
///         away from Ĝ')),  v*_t = v* without its normal part,  fade = min(1, |e|/fade_px)
///   q̇  = J_m⁺ (v_n + v_c + v_t).
/// Image distance then decreases monotonically whatever v* is. The lift divides by n·r̂:
/// when viewSine() = dist(c, plane)/|P̂ − c| < sin(min_view_angle) the plane (nearly)
/// passes through the camera centre c,
/// image distance no longer fixes the position on the plane, and the law stops with
/// kDegenerate. Done after converged_frames frames within converged_px, in contact.
/// Allocation-free per command.
class VisionForceLaw final : public ServoLaw {
 public:
  /// `goal_uv`: the measured image of Ĝ (pixels). Throws InputError on invalid options or
  /// plane.
  VisionForceLaw(CorrectionStep step, const ContactPlane& plane, const Vec2& goal_uv,
                 const VisionForceOptions& options = {});

  LawCommand command(const ServoInput& input) override;

  /// The sine of the angle under which the controller's camera sees the plane at the
  /// model's P̂ (for P̂ on the plane, |n·r̂|): dist(c, plane) / |P̂ − c|. 0 when the plane
  /// passes through the camera centre c.
  double viewSine(const JointVector& q);

 private:
  double viewSine(const PointEstimate& estimate) const;
  Vec3 lift(const Vec3& v, const Vec3& ray) const;

  CorrectionStep step_;
  KinematicsWorkspace ws_;
  ContactPlane plane_;
  Vec2 goal_xy_;
  VisionForceOptions options_;
  int converged_count_ = 0;
  long last_frame_ = -1;
};

}  // namespace viscon
