// Type II motion: P̂ kept on one generating line of a visual constraint surface (paper §3).
#pragma once

#include <string>

#include "viscon/control/servo_law.h"
#include "viscon/surfaces/visual_surface.h"

namespace viscon {

/// Options of a Type II motion.
struct TypeTwoOptions {
  double speed = 0.05;  ///< nominal speed (m/s): > 0 toward the camera, < 0 away from it
  double travel = 0.1;  ///< done after the model's depth of P̂ has changed by this (m, > 0)

  bool isValid(std::string* why = nullptr) const;
};

/// Type II motion (paper §3; DESIGN §4): P̂ keeps contact with the generating line of S at
/// τ₁, i.e. its image stays at X'(τ₁), while it moves along that line.
///   e   = X'(τ₁) − p'                     both image components are corrected,
///   v*  = speed · (c − R)/|c − R|,  R the point on the controller camera's ray through
///         X'(τ₁) (the generating line as the controller knows it; c its centre),
///   q̇  = J_m⁺ (v* + k J_v⁻¹ e).
/// A misplaced camera model tilts v* off the true line; the image error pulls P̂ back onto
/// it. Done when the model depth has changed by `travel`. Allocation-free per command.
class TypeTwoLaw final : public ServoLaw {
 public:
  /// The target is X'(τ₁) of `surface` (the observing camera's image of X(τ₁)).
  TypeTwoLaw(CorrectionStep step, const VisualSurface& surface, double tau1,
             const TypeTwoOptions& options = {});

  LawCommand command(const ServoInput& input) override;

  /// X'(τ₁), image-plane metres.
  const Vec2& target() const { return target_; }

 private:
  CorrectionStep step_;
  KinematicsWorkspace ws_;
  TypeTwoOptions options_;
  Vec2 target_;
  Vec3 direction_;  // unit, toward the camera, along the controller's ray
  double start_depth_ = -1.0;
};

}  // namespace viscon
