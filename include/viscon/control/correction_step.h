// The visual correction of a nominal Cartesian velocity (paper §3, Fig. 2; DESIGN §4).
#pragma once

#include <string>

#include "viscon/camera/camera.h"
#include "viscon/common/types.h"
#include "viscon/robot/damped_least_squares.h"
#include "viscon/robot/dh_chain.h"
#include "viscon/robot/kinematics_workspace.h"

namespace viscon {

/// Gains of the correction step.
struct CorrectionOptions {
  double gain = 10.0;      ///< k (1/s) of ṗ = k J_v⁻¹ e; 0 turns the visual correction off
  double max_speed = 0.5;  ///< cap on |v* + ṗ| (m/s) before the joint mapping; > 0
  DlsOptions dls;          ///< damping schedule of the 3×6 solve

  /// True iff gain is finite and >= 0, max_speed finite and > 0 and dls valid; otherwise
  /// false with the offending field named in *why (when why is not null).
  bool isValid(std::string* why = nullptr) const;
};

/// What the controller's model says about P̂ at the measured joint angles q: its position
/// in the base (= world) frame, its 3×6 position Jacobian J_m, and its projection in the
/// controller's camera (which gives X'_K, i.e. the depth that J_v⁻¹ needs; the image
/// itself is measured, not predicted).
struct PointEstimate {
  Vec3 point = Vec3::Zero();       ///< model P̂, world metres
  Mat36 jacobian = Mat36::Zero();  ///< ∂P̂/∂q of the model, m/rad
  Projection projection;           ///< model P̂ in the controller's camera, eq. (1)
  bool ok() const { return projection.ok(); }
};

/// Outcome of one correction step.
struct CorrectionResult {
  /// False when the model puts P̂ at or behind the controller's camera centre: no depth,
  /// so no J_v⁻¹; qdot is then zero.
  bool ok = false;
  Vec2 image_error = Vec2::Zero();  ///< e = p̂' − p' (desired − measured), image-plane metres
  Vec3 correction = Vec3::Zero();   ///< ṗ = k J_v⁻¹ e along I, J (world, m/s), ⊥ K
  Vec3 velocity = Vec3::Zero();     ///< v* + ṗ after the speed cap (world, m/s)
  JointVector qdot = JointVector::Zero();  ///< J_m⁺ (v* + ṗ), damped (rad/s)
  double damping = 0.0;                    ///< DLS λ used (m/rad); 0 away from singularities
  double min_singular_value = 0.0;         ///< σ_min of J_m (m/rad)
  double depth = 0.0;                      ///< model depth of P̂ from the camera centre (m)
};

/// One step of the visual servo of paper §3 (Fig. 2, eq. 3), for an eye-to-hand camera:
///   e  = p̂' − p'                          (image error: desired − measured, metres)
///   ṗ  = k J_v⁻¹ e = k / X'_K (e_I I + e_J J)   (Cartesian correction, ⊥ K)
///   q̇  = J_m⁺ (v* + ṗ)                     (3×6 damped least squares, orientation free)
/// where X'_K = d_f / depth comes from the *model*'s P̂ projected into the *controller's*
/// camera, and J_m is the model's position Jacobian of P̂ at the measured q. The measured
/// image p' is the only information about the true P̂. Immutable; compute() and its parts
/// are allocation-free given a KinematicsWorkspace built for model().
class CorrectionStep {
 public:
  /// `model`: the controller's arm; `camera`: the controller's belief of the camera;
  /// `point_in_tool`: P̂ in the tool frame (metres). Throws InputError on invalid options
  /// or a non-finite point.
  CorrectionStep(DhChain model, Camera camera, const Vec3& point_in_tool,
                 const CorrectionOptions& options = {});

  const DhChain& model() const { return model_; }
  const Camera& camera() const { return camera_; }
  const Vec3& pointInTool() const { return point_; }
  const CorrectionOptions& options() const { return options_; }
  const DampedLeastSquares& solver() const { return dls_; }

  /// The full step: estimate(q), then the correction of `measured_xy` toward `desired_xy`
  /// (image-plane metres, (X'_I, X'_J)), added to `nominal` (world m/s), mapped to joints.
  CorrectionResult compute(const JointVector& q, const Vec2& measured_xy, const Vec2& desired_xy,
                           const Vec3& nominal, KinematicsWorkspace& ws) const;
  /// As compute(), with both image points in pixels (u, v) of the controller's camera.
  CorrectionResult computeFromPixels(const JointVector& q, const Vec2& measured_uv,
                                     const Vec2& desired_uv, const Vec3& nominal,
                                     KinematicsWorkspace& ws) const;

  /// The model's P̂, J_m and projection at q.
  PointEstimate estimate(const JointVector& q, KinematicsWorkspace& ws) const;
  /// Applies an image error `error` (metres) at `estimate` to `nominal`: fills every field
  /// of the result (the correction scaled by options().gain).
  CorrectionResult correct(const PointEstimate& estimate, const Vec2& error,
                           const Vec3& nominal) const;
  /// Maps a Cartesian velocity of P̂ (world m/s) to joints: caps |velocity| at max_speed,
  /// then the damped least squares of solver() (its schedule, its result to rounding) with
  /// J_m, computed through the 3×3 eigen-decomposition J_m J_mᵀ = U Σ² Uᵀ:
  ///   q̇ = J_mᵀ U (Σ² + λ² I)⁻¹ Uᵀ ṗ.
  /// Fills velocity, qdot, damping and min_singular_value of `out`.
  void toJoints(const PointEstimate& estimate, const Vec3& velocity, CorrectionResult& out) const;

 private:
  DhChain model_;
  Camera camera_;
  Vec3 point_;
  CorrectionOptions options_;
  DampedLeastSquares dls_;
};

}  // namespace viscon
