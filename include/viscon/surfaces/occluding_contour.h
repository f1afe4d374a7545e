// Occluding contours of curved objects (paper §2): the curves on a smooth surface where
// projection rays from the centre of projection graze it. Computed off-line, they are
// feature curves like any edge.
#pragma once

#include <array>

#include "viscon/camera/camera.h"
#include "viscon/common/types.h"
#include "viscon/surfaces/ellipse_arc_feature.h"
#include "viscon/surfaces/segment_feature.h"

namespace viscon {

/// The occluding contour of the sphere (centre `o`, radius `R` > 0, metres) seen from
/// the viewpoint `c`: with d = |c - o|, the full circle of
///   centre o + (R^2 / d^2)(c - o),   radius R sqrt(1 - R^2 / d^2),
/// in the plane with unit normal (c - o)/d. Every contour point p satisfies |p - o| = R
/// and (p - o)·(p - c) = 0 (the ray from c is tangent). Angles start at the world axis
/// least aligned with the normal (see EllipseArcFeature::circleArc). Throws InputError when
/// c is inside or on the sphere (d <= R (1 + 1e-12)) or an input is not finite.
EllipseArcFeature sphereOccludingContour(const Vec3& c, const Vec3& o, double R);
/// As above with c = camera.centre().
EllipseArcFeature sphereOccludingContour(const Camera& camera, const Vec3& o, double R);

/// The two limbs of the finite cylinder {axis_point + t w + r : t in [0, length],
/// r ⟂ w, |r| <= radius} seen from `c`, where w = axis / |axis|. The limbs are the rulings
/// where projection rays are tangent: with e the unit direction from the axis towards c
/// perpendicular to it, rho the distance of c from the axis line and f = w x e, the
/// rulings through axis_point + (R^2/rho) e ± R sqrt(1 - R^2/rho^2) f, each from t = 0 to
/// t = length (element 0 takes +f, element 1 -f). The rims of the end caps, which also
/// bound the silhouette, are not included (build them with circleArc if needed).
/// Throws InputError when c is inside or on the infinite cylinder (rho <= R (1 + 1e-12)),
/// the axis is zero, the radius or length is not positive, or an input is not finite.
std::array<SegmentFeature, 2> cylinderOccludingContour(const Vec3& c, const Vec3& axis_point,
                                                       const Vec3& axis, double radius,
                                                       double length);
/// As above with c = camera.centre().
std::array<SegmentFeature, 2> cylinderOccludingContour(const Camera& camera, const Vec3& axis_point,
                                                       const Vec3& axis, double radius,
                                                       double length);

}  // namespace viscon
