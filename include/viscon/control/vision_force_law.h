// Goal-driven motion with vision and force (paper §5): on a plane in space, seen by the
// PUMA's camera (VisionForceLaw), and along the contact edges of a planar world, seen by a
// 1-D camera (PlanarVisionForceLaw: the model world's and the physics worlds' law).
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

/// Gains and bounds of PlanarVisionForceLaw.
struct PlanarVisionForceOptions {
  double gain = 1.0;       ///< k, 1/s (> 0): tangential speed per unit of image error, over
                           ///< the image rate
  double max_speed = 1.0;  ///< |v_t| ≤ this, configuration units per second (> 0)
  double push_speed = 0.0;  ///< |v_n|: the push into the contact (≥ 0)
  double tilt = 0.0;        ///< the force controller's error: the push turned by this into
                            ///< the direction of sliding, radians, in [0, π/2)
  double tolerance = 0.0;   ///< converged when |error| < this (the error's unit, ≥ 0)

  bool isValid(std::string* why = nullptr) const;
};

/// One command of PlanarVisionForceLaw.
struct PlanarVisionForceCommand {
  Vec2 velocity = Vec2::Zero();  ///< v = v_n + v_t t, configuration units per second
  double tangential = 0.0;       ///< v_t along t = R(+90°) n
  bool converged = false;        ///< |error| < tolerance: v_t = 0, the motion sticks
};

/// Goal-driven vision + force in a planar world (paper §5; DESIGN §4, §7): the robot keeps
/// its contact and slides along the contact edges, across concave corners, until the
/// sensed image of P̂ reaches the goal's image. With n the sensed contact normal (unit, into
/// free space), t = R(+90°) n its tangent, e = x_goal − x the image error and j = dx/ds the
/// image Jacobian of P̂ along t (e and j in one image unit, metres or pixels):
///   v_t = clamp(k e / j, −v_max, v_max),  v_t = 0 when |e| < tolerance or |j| ≤ 1e-12
///   v_n = −v_push R(−α σ) n,  σ = +1 for v_t ≥ 0, −1 otherwise (α: the tilt)
///   v   = v_n + v_t t.
/// Along a line in front of the camera the image is monotone (j keeps its sign: dx/ds ∝
/// t × (P̂ − c)), so |e| decreases exactly in the sense sign(e j) (slideSense), and the law
/// stops only where e vanishes, at a convex corner (contact lost) or on sticking. The model
/// world's force controller commands the edge's tangent turned into the edge by its control
/// error; with Coulomb friction μ that sticks at once when the angle reaches 90° − atan μ
/// (sticksAtOnce).
/// The model world integrates the law exactly (event by event along the edges); the
/// physics worlds command v at every control tick.
class PlanarVisionForceLaw {
 public:
  /// Throws InputError on invalid options.
  explicit PlanarVisionForceLaw(const PlanarVisionForceOptions& options = {});

  /// The command at sensed normal `normal` (unit), image error `error` and image rate
  /// `image_rate` along t = R(+90°) normal.
  PlanarVisionForceCommand command(const Vec2& normal, double error, double image_rate) const;

  /// The sense along a tangent in which |error| decreases, given the image rate along it:
  /// +1, −1, or 0 when either is 0 or not finite.
  static int slideSense(double error, double image_rate);
  /// Whether a command along the edge's tangent turned into the edge by `angle` radians
  /// sticks under Coulomb friction μ = `friction`: its tangential part cos(angle) is at most
  /// μ times its normal part sin(angle), i.e. angle ≥ 90° − atan μ.
  static bool sticksAtOnce(double angle, double friction);

  const PlanarVisionForceOptions& options() const { return options_; }

 private:
  PlanarVisionForceOptions options_;
};

}  // namespace viscon
