// A rigid transform: the pose of a frame in another frame.
#pragma once

#include "viscon/common/types.h"

namespace viscon {

/// The pose of a frame B in a frame A: a point with coordinates p_B in B has coordinates
/// p_A = rotation · p_B + position in A. `rotation` is a proper rotation (columns are B's
/// axes in A); `position` is B's origin in A, metres. A plain value, allocation-free.
struct Pose {
  Mat3 rotation = Mat3::Identity();
  Vec3 position = Vec3::Zero();

  /// The identity transform.
  static Pose identity() { return Pose{}; }
  /// A pure translation by `t` (metres).
  static Pose translation(const Vec3& t) { return Pose{Mat3::Identity(), t}; }

  /// The homogeneous 4×4 matrix [rotation position; 0 0 0 1].
  Eigen::Matrix4d matrix() const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = rotation;
    m.topRightCorner<3, 1>() = position;
    return m;
  }
  /// Coordinates in A of the point with coordinates `p` in B.
  Vec3 operator*(const Vec3& p) const { return rotation * p + position; }
  /// Composition: (A←B) * (B←C) = (A←C).
  Pose operator*(const Pose& other) const {
    return Pose{rotation * other.rotation, rotation * other.position + position};
  }
  /// The inverse transform (B←A).
  Pose inverse() const {
    const Mat3 rt = rotation.transpose();
    return Pose{rt, -(rt * position)};
  }
};

/// Throws InputError naming `what` unless `pose` is finite and its rotation is proper
/// orthonormal (RᵀR = I and det R = +1, each to 1e-9).
void requireValidPose(const Pose& pose, std::string_view what);

}  // namespace viscon
