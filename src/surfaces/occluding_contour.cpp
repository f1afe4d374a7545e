#include "viscon/surfaces/occluding_contour.h"

#include <cmath>
#include <numbers>
#include <string>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {
constexpr double kInsideTolerance = 1e-12;
}  // namespace

EllipseArcFeature sphereOccludingContour(const Vec3& c, const Vec3& o, double R) {
  requireFinite(c, "sphere occluding contour viewpoint");
  requireFinite(o, "sphere occluding contour centre");
  requirePositive(R, "sphere occluding contour radius");
  const Vec3 to_view = c - o;
  const double d = to_view.norm();
  if (!(d > R * (1 + kInsideTolerance)))
    throw InputError("sphere occluding contour: the camera " + format(c) +
                     " is inside or on the sphere (centre " + format(o) + ", radius " +
                     std::to_string(R) + "); it has no occluding contour from there");
  const double ratio = R / d;
  const Vec3 centre = o + ratio * ratio * to_view;
  const double radius = R * std::sqrt(1 - ratio * ratio);
  return EllipseArcFeature::circleArc(centre, to_view / d, radius, 0.0, 2.0 * std::numbers::pi);
}

EllipseArcFeature sphereOccludingContour(const Camera& camera, const Vec3& o, double R) {
  return sphereOccludingContour(camera.centre(), o, R);
}

std::array<SegmentFeature, 2> cylinderOccludingContour(const Vec3& c, const Vec3& axis_point,
                                                       const Vec3& axis, double radius,
                                                       double length) {
  requireFinite(c, "cylinder occluding contour viewpoint");
  requireFinite(axis_point, "cylinder occluding contour axis point");
  requireFinite(axis, "cylinder occluding contour axis");
  requirePositive(radius, "cylinder occluding contour radius");
  requirePositive(length, "cylinder occluding contour length");
  if (!(axis.norm() > 0))
    throw InputError("cylinder occluding contour axis: expected a non-zero direction");
  const Vec3 w = axis.normalized();
  const Vec3 rel = c - axis_point;
  const Vec3 perp = rel - rel.dot(w) * w;
  const double rho = perp.norm();
  if (!(rho > radius * (1 + kInsideTolerance)))
    throw InputError("cylinder occluding contour: the camera " + format(c) +
                     " is inside or on the infinite cylinder (distance " + std::to_string(rho) +
                     " from the axis, radius " + std::to_string(radius) +
                     "); it has no occluding contour from there");
  const Vec3 e = perp / rho;
  const Vec3 f = w.cross(e);
  const double ratio = radius / rho;
  // In the cross-section the tangent points from a point at distance rho lie at
  // (R^2/rho) e ± R sqrt(1 - R^2/rho^2) f: the radius is perpendicular to the ray there.
  const Vec3 along = radius * ratio * e;
  const Vec3 across = radius * std::sqrt(1 - ratio * ratio) * f;
  const Vec3 p_plus = axis_point + along + across;
  const Vec3 p_minus = axis_point + along - across;
  return {SegmentFeature(p_plus, p_plus + length * w),
          SegmentFeature(p_minus, p_minus + length * w)};
}

std::array<SegmentFeature, 2> cylinderOccludingContour(const Camera& camera, const Vec3& axis_point,
                                                       const Vec3& axis, double radius,
                                                       double length) {
  return cylinderOccludingContour(camera.centre(), axis_point, axis, radius, length);
}

}  // namespace viscon
