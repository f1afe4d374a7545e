// Fixed-size Eigen types of the 6-joint arm. Fixed sizes keep every kinematics call free
// of heap allocation.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string_view>

namespace viscon {

/// Number of joints of the arms modelled by DhChain (the PUMA 560 and its variants).
inline constexpr int kArmJoints = 6;

/// Joint angles q (radians), joint 1 first; also joint rates q̇ (rad/s).
using JointVector = Eigen::Matrix<double, kArmJoints, 1>;
/// A spatial velocity [v; ω] (m/s, rad/s): linear part first, then angular.
using Vec6 = Eigen::Matrix<double, 6, 1>;
/// 6×6 matrix, e.g. a geometric Jacobian: rows [v; ω], columns joints 1..6.
using Mat6 = Eigen::Matrix<double, 6, 6>;
/// 3×6 matrix, e.g. the position Jacobian ∂p/∂q (m/rad) of a point.
using Mat36 = Eigen::Matrix<double, 3, kArmJoints>;

/// A JointVector from user-supplied numbers (a file, a command line). Throws InputError,
/// naming `what`, unless `values` holds exactly kArmJoints finite numbers (radians).
JointVector toJointVector(std::span<const double> values, std::string_view what);

/// Throws InputError naming `what` and the first offending joint (1-based) unless every
/// component of `q` is finite. Allocation-free when `q` is valid.
void requireFiniteJoints(const JointVector& q, std::string_view what);

}  // namespace viscon
