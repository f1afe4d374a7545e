// Damped least-squares inverse kinematics of velocity, with a damping schedule that
// switches on only near singularities.
#pragma once

#include <string>

#include "viscon/common/types.h"
#include "viscon/robot/robot_types.h"

namespace viscon {

/// The damping schedule (Nakamura & Hanafusa 1986; Chiaverini 1997) on σ_min, the smallest
/// singular value of J:
///   λ² = 0                                      if σ_min ≥ singular_threshold,
///   λ² = max_damping² · (1 − (σ_min / ε)²)      otherwise (ε = singular_threshold),
/// so λ grows continuously from 0 at σ_min = ε to max_damping at σ_min = 0. The singular
/// values of a 6×6 geometric Jacobian mix metres (translational directions) and radians
/// (rotational), so both numbers are in J's own units.
struct DlsOptions {
  double singular_threshold = 0.05;  ///< ε > 0: damping is zero when σ_min ≥ ε
  double max_damping = 0.05;         ///< λ_max > 0: the damping at σ_min = 0

  /// True iff both numbers are finite and > 0; otherwise false and, if `why` is not null,
  /// a sentence naming the bad field.
  bool isValid(std::string* why) const;
};

/// The outcome of one solve.
struct DlsResult {
  JointVector qdot = JointVector::Zero();  ///< joint rates (rad/s)
  double damping = 0.0;             ///< λ used (J's units); 0 away from singularities
  double min_singular_value = 0.0;  ///< σ_min of J
  bool damped() const { return damping > 0.0; }
};

/// q̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ ẋ with λ from the schedule of DlsOptions: the q̇ that minimises
/// |J q̇ − ẋ|² + λ² |q̇|². With λ = 0 it is J⁻¹ ẋ (6×6) or the minimum-norm solution J⁺ ẋ
/// (3×6). Computed through the SVD J = U Σ Vᵀ as q̇ = Σ_i σ_i / (σ_i² + λ²) v_i u_iᵀ ẋ,
/// which is finite at every configuration, exactly singular ones included. Immutable and
/// allocation-free per solve.
class DampedLeastSquares {
 public:
  /// Throws InputError (naming the field) unless `options.isValid()`.
  explicit DampedLeastSquares(const DlsOptions& options = {});

  const DlsOptions& options() const { return options_; }

  /// For a 6×6 geometric Jacobian and a spatial velocity ẋ = [v; ω] (m/s, rad/s).
  /// Throws InputError on a non-finite J or ẋ.
  DlsResult solve(const Mat6& jacobian, const Vec6& xdot) const;
  /// For a 3×6 position Jacobian and a point velocity ṗ (m/s) — the correction
  /// q̇ = J⁺ ṗ of DESIGN §4 with the orientation left free. Throws on non-finite input.
  DlsResult solve(const Mat36& jacobian, const Vec3& pdot) const;

  /// λ for a given σ_min, per the schedule above.
  double dampingFor(double min_singular_value) const;

 private:
  DlsOptions options_;
};

}  // namespace viscon
