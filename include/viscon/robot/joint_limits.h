// Joint limits of an arm.
#pragma once

#include <string_view>

#include "viscon/robot/robot_types.h"

namespace viscon {

/// Closed joint ranges lower_i ≤ q_i ≤ upper_i (radians), joint 1 first. Limits are checked
/// on the literal angle: q_i and q_i + 2π are different joint positions for a joint whose
/// range spans more than 2π (PUMA joint 6), so nothing is wrapped. An immutable value.
class JointLimits {
 public:
  /// Throws InputError unless every bound is non-NaN (±infinity is allowed: no limit) and
  /// lower_i ≤ upper_i; the message names the joint (1-based).
  JointLimits(const JointVector& lower, const JointVector& upper);

  /// No limits at all (every range is (−∞, ∞)).
  static JointLimits unlimited();
  /// From degrees, for tables written that way.
  static JointLimits fromDegrees(const JointVector& lower_deg, const JointVector& upper_deg);

  const JointVector& lower() const { return lower_; }  ///< radians
  const JointVector& upper() const { return upper_; }  ///< radians

  /// True iff every q_i is inside its closed range (a NaN is never inside).
  bool contains(const JointVector& q) const { return firstViolation(q) < 0; }
  /// The 0-based index of the first joint outside its range (or NaN), or −1 if none.
  int firstViolation(const JointVector& q) const;
  /// Throws InputError unless contains(q). The message names `what`, the joint (1-based,
  /// "joint 3"), its value and its range in degrees. Allocation-free when q is inside.
  void check(const JointVector& q, std::string_view what) const;
  /// q with each component clamped into its range (NaN stays NaN).
  JointVector clamp(const JointVector& q) const;

 private:
  JointVector lower_;
  JointVector upper_;
};

}  // namespace viscon
