#include "viscon/surfaces/ellipse_arc_feature.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kZeroTolerance = 1e-12;
constexpr double kOrthogonalTolerance = 1e-9;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void requireAngleRange(double angle_min, double angle_max, const char* what) {
  requireFinite(angle_min, std::string(what) + " angle_min");
  requireFinite(angle_max, std::string(what) + " angle_max");
  if (!(angle_max > angle_min))
    throw InputError(std::string(what) + ": empty angle range [" + num(angle_min) + ", " +
                     num(angle_max) + "]; expected angle_min < angle_max (radians)");
  if (angle_max - angle_min > kTwoPi * (1 + kZeroTolerance))
    throw InputError(std::string(what) + ": angle range [" + num(angle_min) + ", " +
                     num(angle_max) + "] is longer than one turn; expected at most 2 pi");
}

}  // namespace

EllipseArcFeature::EllipseArcFeature(const Vec3& centre, const Vec3& u, const Vec3& v,
                                     double angle_min, double angle_max)
    : o_(centre), u_(u), v_(v), t0_(angle_min), t1_(angle_max) {
  requireFinite(centre, "ellipse arc feature centre");
  requireFinite(u, "ellipse arc feature semi-axis u");
  requireFinite(v, "ellipse arc feature semi-axis v");
  const double zero = kZeroTolerance * centre.norm() + 1e-300;
  if (u.norm() <= zero || v.norm() <= zero)
    throw InputError("ellipse arc feature: zero radius (semi-axis lengths " + num(u.norm()) + ", " +
                     num(v.norm()) + "); expected two non-zero semi-axes");
  if (std::abs(u.dot(v)) > kOrthogonalTolerance * u.norm() * v.norm())
    throw InputError(
        "ellipse arc feature: semi-axes u and v are not orthogonal (u·v = " + num(u.dot(v)) + ")");
  requireAngleRange(angle_min, angle_max, "ellipse arc feature");
}

EllipseArcFeature EllipseArcFeature::circleArc(const Vec3& centre, const Vec3& normal,
                                               double radius, double angle_min, double angle_max,
                                               const std::optional<Vec3>& reference) {
  requireFinite(centre, "circle arc feature centre");
  requireFinite(normal, "circle arc feature normal");
  requireFinite(radius, "circle arc feature radius");
  if (!(radius > kZeroTolerance * centre.norm()))
    throw InputError("circle arc feature: zero radius " + num(radius) +
                     "; expected a radius > 0 (metres)");
  if (!(normal.norm() > 0))
    throw InputError("circle arc feature normal: expected a non-zero vector");
  requireAngleRange(angle_min, angle_max, "circle arc feature");
  const Vec3 n = normal.normalized();
  Vec3 e1;
  if (reference) {
    requireFinite(*reference, "circle arc feature reference");
    e1 = *reference - reference->dot(n) * n;
    if (!(e1.norm() > 1e-9 * reference->norm()))
      throw InputError(
          "circle arc feature reference: parallel to the normal; expected a direction in "
          "the circle's plane");
  } else {
    int k = 0;
    n.cwiseAbs().minCoeff(&k);
    const Vec3 axis = Vec3::Unit(k);
    e1 = axis - axis.dot(n) * n;
  }
  e1.normalize();
  const Vec3 e2 = n.cross(e1);
  return EllipseArcFeature(centre, radius * e1, radius * e2, angle_min, angle_max);
}

bool EllipseArcFeature::closed() const {
  return t1_ - t0_ >= kTwoPi * (1 - kZeroTolerance);
}

Vec3 EllipseArcFeature::point(double tau) const {
  return o_ + u_ * std::cos(tau) + v_ * std::sin(tau);
}

Vec3 EllipseArcFeature::derivative(double tau) const {
  return -u_ * std::sin(tau) + v_ * std::cos(tau);
}

std::string EllipseArcFeature::describe() const {
  return "ellipse arc about " + format(o_) + " with semi-axes " + format(u_) + ", " + format(v_) +
         " over [" + num(t0_) + ", " + num(t1_) + "] rad";
}

}  // namespace viscon
