// Fixed-size Eigen types used across viscon. Fixed sizes keep every hot path free of heap
// allocation.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace viscon {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Mat23 = Eigen::Matrix<double, 2, 3>;
using Mat12 = Eigen::Matrix<double, 1, 2>;

/// 2-D cross product (z component of the 3-D cross product of (a,0) and (b,0)).
inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// `v` rotated by +90 degrees (counter-clockwise).
inline Vec2 rotateCcw90(const Vec2& v) { return Vec2(-v.y(), v.x()); }

/// Lexicographic order of points: by x, then by y (a strict weak order for sorting).
inline bool lexLess(const Vec2& p, const Vec2& q) {
  return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
}

/// `v` rotated by `angle` radians (counter-clockwise for angle > 0).
inline Vec2 rotated(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace viscon
