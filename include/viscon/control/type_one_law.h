// Type I motion: P̂ kept on a visual constraint surface while it moves along it (paper §3).
#pragma once

#include <string>

#include "viscon/control/servo_law.h"
#include "viscon/surfaces/visual_surface.h"

namespace viscon {

/// Options of a Type I motion.
struct TypeOneOptions {
  double speed = 0.05;   ///< nominal speed along the feature (m/s); > 0 moves toward tau_end
  double tau_end = 1.0;  ///< the motion is done when the measured image reaches this tau

  bool isValid(std::string* why = nullptr) const;
};

/// Type I motion (paper §3; DESIGN §4): P̂ keeps contact with S(τ, λ) of eq. (2), i.e.
/// its image stays on the image curve X'(τ), while it moves along the feature.
///
/// At each tick, with p' the measured image of P̂ (image-plane metres) and τ* the
/// parameter of the nearest image-curve point X'(τ*) (VisualSurface::imageDistance):
///   n̂  = unit normal of the image curve at τ* (the tangent dX'/dτ turned by 90°),
///   e   = ((X'(τ*) − p') · n̂) n̂         only the normal component is corrected,
///   v*  = speed · X_τ(τ*) / |X_τ(τ*)|   the feature's tangent, which is tangent to S on
///                                       the whole generating line through X(τ*),
///   q̇  = CorrectionStep: J_m⁺ (v* + k J_v⁻¹ e).
/// The surface's camera is the observing camera: its image curve is what the camera sees
/// of the feature. The motion is done when τ* passes tau_end. Before the first frame, the
/// law moves at v* along the tangent at tau_start. The surface queries allocate (they
/// belong to the surfaces module); the correction step itself does not.
class TypeOneLaw final : public ServoLaw {
 public:
  /// `tau_start`: the feature parameter where the motion starts (used until the first
  /// frame). Throws InputError on invalid options.
  TypeOneLaw(CorrectionStep step, VisualSurface surface, double tau_start,
             const TypeOneOptions& options = {});

  LawCommand command(const ServoInput& input) override;

  const VisualSurface& surface() const { return surface_; }
  /// τ* of the last frame.
  double tau() const { return tau_; }

 private:
  CorrectionStep step_;
  KinematicsWorkspace ws_;
  VisualSurface surface_;
  TypeOneOptions options_;
  double tau_;
  Vec2 error_ = Vec2::Zero();
  long frame_ = -1;
};

}  // namespace viscon
