// A straight object edge: the simplest feature curve of a visual constraint surface.
#pragma once

#include <string>

#include "viscon/common/types.h"

namespace viscon {

/// A straight feature edge from `a` to `b` in world coordinates (metres):
///   X(tau) = a + tau (b - a),   dX/dtau = b - a,   tau in [0, 1].
/// Its visual constraint surface (paper eq. 2) is planar: it lies in the plane through the
/// camera centre c, a and b. point() and derivative() also evaluate the supporting line
/// outside [0, 1]; the surface itself uses only [tauMin(), tauMax()].
class SegmentFeature {
 public:
  /// Throws InputError when a or b is not finite, or when the edge has zero length
  /// (|b - a| <= 1e-12 max(|a|, |b|)).
  SegmentFeature(const Vec3& a, const Vec3& b);

  const Vec3& start() const { return a_; }  ///< a = X(0)
  const Vec3& end() const { return b_; }    ///< b = X(1)
  static constexpr double tauMin() { return 0.0; }
  static constexpr double tauMax() { return 1.0; }

  /// X(tau) = a + tau (b - a), metres.
  Vec3 point(double tau) const { return a_ + tau * (b_ - a_); }
  /// dX/dtau = b - a (metres per unit tau), the same for every tau.
  Vec3 derivative(double /*tau*/) const { return b_ - a_; }
  /// |b - a|, metres.
  double length() const { return (b_ - a_).norm(); }
  /// "segment (ax, ay, az)-(bx, by, bz)", for messages.
  std::string describe() const;

 private:
  Vec3 a_, b_;
};

}  // namespace viscon
