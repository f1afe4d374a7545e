#include "viscon/surfaces/point_surface2d.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {

constexpr double kTolerance = 1e-12;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

double polygonArea(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross2(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

}  // namespace

PointSurface2D::PointSurface2D(const Camera2D& camera, const Vec2& feature, SurfaceOptions options)
    : camera_(camera), a_(feature), options_(std::move(options)) {
  requireFinite(feature, "point feature");
  const std::string who =
      "visual surface of '" + options_.name + "' (point feature " + format(feature) + ")";
  std::string why;
  if (!options_.isValid(&why)) throw InputError(who + ": " + why);
  const Projection proj = camera_.project(a_);
  if (!proj.ok())
    throw InputError(who +
                     ": the feature point is at or behind the centre of projection "
                     "(depth " +
                     num(camera_.depth(a_)) + " m); it must be in front of the camera (depth > 0)");
  image_ = proj.image;
  sigma_ = 1.0 - camera_.focalLength() / camera_.depth(a_);
  // S(lambda) has depth (1 - lambda sigma) D(A): it must stay positive over the range.
  const double worst = std::max(lambdaMin() * sigma_, lambdaMax() * sigma_);
  if (!(worst < 1.0 - kTolerance))
    throw InputError(who + ": lambda range [" + num(lambdaMin()) + ", " + num(lambdaMax()) +
                     "] reaches the centre of projection (lambda sigma = " + num(worst) +
                     " >= 1); expected every surface point in front of the camera");
}

Vec2 PointSurface2D::point(double lambda) const {
  return a_ + lambda * sigma_ * (camera_.centre() - a_) + offset_;
}

GeneratingLine2D PointSurface2D::generatingLine() const {
  GeneratingLine2D g;
  g.origin = feature();
  g.direction = (camera_.centre() - a_).normalized();
  g.image_point = imagePoint();
  g.start = point(lambdaMin());
  g.end = point(lambdaMax());
  return g;
}

Vec2 PointSurface2D::normal() const {
  const Vec2 d = (camera_.centre() - a_).normalized();
  return Vec2(d.y(), -d.x());
}

SurfacePoint2D PointSurface2D::nearestPoint(const Vec2& q) const {
  const Vec2 p0 = point(lambdaMin()), p1 = point(lambdaMax());
  const Vec2 d = p1 - p0;
  const double t =
      d.squaredNorm() > 0 ? std::clamp((q - p0).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  SurfacePoint2D out;
  out.lambda = lambdaMin() + t * (lambdaMax() - lambdaMin());
  out.point = p0 + t * d;
  out.distance = (q - out.point).norm();
  return out;
}

double PointSurface2D::lambdaOfDepth(double depth) const {
  if (std::abs(sigma_) < 1e-14) return 0.0;  // A on the image line: every lambda is A
  return (1.0 - depth / camera_.depth(a_)) / sigma_;
}

SideWitness2D PointSurface2D::witness(const Vec2& q) const {
  SideWitness2D out;
  const Vec2 qw = q - offset_;
  const Projection proj = camera_.project(qw);
  out.status = proj.status;
  if (!proj.ok()) return out;
  out.value = proj.image.xi - image_.xi;
  out.lambda = lambdaOfDepth(camera_.depth(qw));
  const double tol = kTolerance * std::max({1.0, std::abs(lambdaMin()), std::abs(lambdaMax())});
  out.in_lambda_range = out.lambda >= lambdaMin() - tol && out.lambda <= lambdaMax() + tol;
  return out;
}

std::optional<SurfaceHit2D> PointSurface2D::intersectSegment(const Vec2& p0, const Vec2& p1) const {
  requireFinite(p0, "segment start");
  requireFinite(p1, "segment end");
  const Vec2 s0 = point(lambdaMin()), s1 = point(lambdaMax());
  const Vec2 e = p1 - p0, f = s1 - s0;
  const double den = cross2(e, f);
  if (!(std::abs(den) > 1e-14 * e.norm() * f.norm())) return std::nullopt;
  const double u = cross2(s0 - p0, f) / den;
  const double m = cross2(s0 - p0, e) / den;
  if (u < -kTolerance || u > 1 + kTolerance || m < -kTolerance || m > 1 + kTolerance)
    return std::nullopt;
  const double mc = std::clamp(m, 0.0, 1.0);
  return SurfaceHit2D{lambdaMin() + mc * (lambdaMax() - lambdaMin()), std::clamp(u, 0.0, 1.0),
                      s0 + mc * f};
}

std::optional<SurfaceHit2D> PointSurface2D::intersectRay(const Vec2& origin,
                                                         const Vec2& direction) const {
  requireFinite(origin, "ray origin");
  requireFinite(direction, "ray direction");
  if (!(direction.norm() > 0))
    throw InputError("ray direction: expected a non-zero vector, got " + format(direction));
  const Vec2 s0 = point(lambdaMin()), s1 = point(lambdaMax());
  const Vec2 f = s1 - s0;
  const double den = cross2(direction, f);
  if (!(std::abs(den) > 1e-14 * direction.norm() * f.norm())) return std::nullopt;
  const double u = cross2(s0 - origin, f) / den;
  const double m = cross2(s0 - origin, direction) / den;
  if (u < -kTolerance || m < -kTolerance || m > 1 + kTolerance) return std::nullopt;
  const double mc = std::clamp(m, 0.0, 1.0);
  return SurfaceHit2D{lambdaMin() + mc * (lambdaMax() - lambdaMin()), std::max(u, 0.0),
                      s0 + mc * f};
}

std::pair<double, double> PointSurface2D::depthRange() const {
  // S(lambda) has depth D - lambda (D - d_f).
  const double d = camera_.depth(a_), df = camera_.focalLength();
  const double d0 = d - lambdaMin() * (d - df), d1 = d - lambdaMax() * (d - df);
  return {std::min(d0, d1), std::max(d0, d1)};
}

std::vector<Vec2> PointSurface2D::bandPolygon(double visual_px) const {
  requireVisualPx(visual_px);
  const double eps = visual_px * camera_.sensor().pixel_width;
  const auto [d_lo, d_hi] = depthRange();
  std::vector<Vec2> poly = {camera_.unprojectAtDepth(image_.xi - eps, d_lo),
                            camera_.unprojectAtDepth(image_.xi + eps, d_lo),
                            camera_.unprojectAtDepth(image_.xi + eps, d_hi),
                            camera_.unprojectAtDepth(image_.xi - eps, d_hi)};
  if (polygonArea(poly) < 0) std::reverse(poly.begin(), poly.end());
  for (Vec2& v : poly) v += offset_;
  return poly;
}

bool PointSurface2D::inBand(const Vec2& q, double visual_px) const {
  requireVisualPx(visual_px);
  const Vec2 qw = q - offset_;
  const Projection proj = camera_.project(qw);
  if (!proj.ok()) return false;
  const double eps = visual_px * camera_.sensor().pixel_width;
  if (std::abs(proj.image.xi - image_.xi) > eps) return false;
  const auto [d_lo, d_hi] = depthRange();
  const double d = camera_.depth(qw);
  return d >= d_lo && d <= d_hi;
}

std::optional<double> PointSurface2D::bandHalfWidth(const Vec2& q, double visual_px) const {
  requireVisualPx(visual_px);
  const Vec2 qw = q - offset_;
  if (!camera_.project(qw).ok()) return std::nullopt;
  return visual_px * camera_.sensor().pixel_width * camera_.depth(qw) / camera_.focalLength();
}

bool PointSurface2D::inFieldOfView() const {
  return camera_.onSensor(image_.xi);
}

bool PointSurface2D::bandInFieldOfView(double visual_px) const {
  requireVisualPx(visual_px);
  const double eps = visual_px * camera_.sensor().pixel_width;
  return camera_.onSensor(image_.xi - eps) && camera_.onSensor(image_.xi + eps);
}

PointSurface2D PointSurface2D::translated(const Vec2& t) const {
  requireFinite(t, "surface translation");
  PointSurface2D out = *this;
  out.offset_ += t;
  return out;
}

}  // namespace viscon
