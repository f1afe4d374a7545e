// A curved feature: an arc of an ellipse (or circle) in space, e.g. the rim of a peg.
#pragma once

#include <optional>
#include <string>

#include "viscon/common/types.h"

namespace viscon {

/// An elliptical arc in world coordinates (metres):
///   X(tau) = o + u cos(tau) + v sin(tau),   dX/dtau = -u sin(tau) + v cos(tau),
/// tau in [angle_min, angle_max] (radians), with u and v the two orthogonal semi-axis
/// vectors. A full ellipse has angle_max - angle_min = 2 pi. The arc's plane has unit
/// normal u x v / |u x v|; tau turns counter-clockwise about it. The image of the arc
/// under eq. (1) is an arc of a conic, and its visual constraint surface lies on the
/// quadric cone through the centre of projection and the ellipse.
class EllipseArcFeature {
 public:
  /// Throws InputError when a vector or angle is not finite, when a semi-axis has zero
  /// length (|u| or |v| <= 1e-12 |o| + 1e-300), when u and v are not orthogonal
  /// (|u·v| > 1e-9 |u||v|), or when the angle range is empty (angle_max <= angle_min) or
  /// longer than one turn (angle_max - angle_min > 2 pi (1 + 1e-12)).
  EllipseArcFeature(const Vec3& centre, const Vec3& u, const Vec3& v, double angle_min,
                    double angle_max);

  /// The circular arc of radius `radius` > 0 about `centre` in the plane with normal
  /// `normal` (any non-zero length): u = radius e1, v = radius (n x e1), where e1 is
  /// `reference` made orthogonal to n and normalised, or, when no reference is given, the
  /// world axis least aligned with n made orthogonal to n. Angles are measured from e1,
  /// counter-clockwise about n. Throws InputError on a non-positive radius, a zero normal,
  /// a reference parallel to the normal, or an empty angle range.
  static EllipseArcFeature circleArc(const Vec3& centre, const Vec3& normal, double radius,
                                     double angle_min, double angle_max,
                                     const std::optional<Vec3>& reference = std::nullopt);

  const Vec3& centre() const { return o_; }
  const Vec3& axisU() const { return u_; }  ///< the semi-axis at tau = 0
  const Vec3& axisV() const { return v_; }  ///< the semi-axis at tau = pi / 2
  /// Unit normal u x v / |u x v| of the arc's plane.
  Vec3 normal() const { return u_.cross(v_).normalized(); }
  double tauMin() const { return t0_; }
  double tauMax() const { return t1_; }
  /// True when the arc is a whole ellipse (its range is 2 pi to 1e-12).
  bool closed() const;

  /// X(tau), metres.
  Vec3 point(double tau) const;
  /// dX/dtau, metres per radian.
  Vec3 derivative(double tau) const;
  /// "ellipse arc about (x, y, z) ...", for messages.
  std::string describe() const;

 private:
  Vec3 o_, u_, v_;
  double t0_, t1_;
};

}  // namespace viscon
