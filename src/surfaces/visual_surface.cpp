// VisualSurface: construction, evaluation, normals, bounding curves, the side witness, the
// sensing-resolution band and translation. Nearest points and intersections are in
// visual_surface_queries.cpp.
#include "viscon/surfaces/visual_surface.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "minimize_1d.h"
#include "surface_pieces.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kDegenerateTolerance = 1e-12;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

struct DepthExtremes {
  double min_depth, min_tau, max_depth;
};

// The extreme depths of the feature over its tau range: at the vertices of straight
// features; for an arc D(tau) = D(o) + A cos(tau) + B sin(tau) with A = -K·u, B = -K·v,
// whose extremes are at atan2(B, A) (max) and that plus pi (min) when inside the arc,
// otherwise at its ends.
DepthExtremes depthExtremes(const FeatureCurve& feature, const Camera& camera) {
  std::vector<double> taus;
  if (const PolylineFeature* p = feature.polyline()) {
    for (int i = 0; i <= p->pieceCount(); ++i) taus.push_back(i);
  } else {
    taus = {feature.tauMin(), feature.tauMax()};
  }
  if (const EllipseArcFeature* e = feature.ellipseArc()) {
    const double A = -camera.axisK().dot(e->axisU()), B = -camera.axisK().dot(e->axisV());
    const double phi = std::atan2(B, A);
    for (double t : {phi, phi + std::numbers::pi}) {
      double rel = std::fmod(t - e->tauMin(), kTwoPi);
      if (rel < 0) rel += kTwoPi;
      if (rel <= e->tauMax() - e->tauMin()) taus.push_back(e->tauMin() + rel);
    }
  }
  DepthExtremes out{std::numeric_limits<double>::infinity(), 0.0,
                    -std::numeric_limits<double>::infinity()};
  for (double t : taus) {
    const double d = camera.depth(feature.point(t));
    if (d < out.min_depth) out = {d, t, out.max_depth};
    out.max_depth = std::max(out.max_depth, d);
  }
  return out;
}

std::vector<Vec2> imageVertices(const std::vector<detail::SegmentPiece>& pieces,
                                const FeatureCurve& feature, const Camera& camera,
                                std::vector<double>* depths) {
  std::vector<Vec2> image;
  const int n = static_cast<int>(pieces.size());
  for (int i = 0; i <= n; ++i) {
    const Vec3 X = feature.point(i == n ? feature.tauMax() : feature.tauMin() + i);
    const ImageCoords ic = camera.project(X).image;
    image.emplace_back(ic.xi, ic.xj);
    depths->push_back(camera.depth(X));
  }
  return image;
}

}  // namespace

VisualSurface::VisualSurface(const Camera& camera, FeatureCurve feature, SurfaceOptions options)
    : camera_(camera), feature_(std::move(feature)), options_(std::move(options)) {
  validate();
}

void VisualSurface::validate() const {
  const std::string who = "visual surface of '" + options_.name + "' (" + feature_.describe() + ")";
  std::string why;
  if (!options_.isValid(&why)) throw InputError(who + ": " + why);
  const Vec3& c = camera_.centre();
  const DepthExtremes depth = depthExtremes(feature_, camera_);
  if (!(depth.min_depth > kDegenerateTolerance * camera_.focalLength()))
    throw InputError(who + ": the feature point X(" + num(depth.min_tau) +
                     ") = " + format(feature_.point(depth.min_tau)) +
                     " is at or behind the centre of projection (depth " + num(depth.min_depth) +
                     " m); every feature point must be in front of the camera (depth > 0)");
  const detail::LambdaRange range = detail::lambdaRange(options_, camera_);
  for (const detail::SegmentPiece& piece : detail::straightPieces(feature_, camera_, range)) {
    const Vec3 a = piece.feature(0), b = piece.feature(1);
    if (piece.planeNormal().norm() <= kDegenerateTolerance * (a - c).norm() * (b - a).norm())
      throw InputError(who + ": the edge " + format(a) + "-" + format(b) +
                       " is seen end-on (its line passes through the centre of projection), "
                       "so its image is a single point");
  }
  if (const EllipseArcFeature* e = feature_.ellipseArc()) {
    const double h = e->normal().dot(e->centre() - c);
    const double scale = (e->centre() - c).norm() + e->axisU().norm() + e->axisV().norm();
    if (std::abs(h) <= kDegenerateTolerance * scale)
      throw InputError(who +
                       ": the arc is seen edge-on (its plane passes through the centre "
                       "of projection), so its image is a line");
  }
  // Every point must stay in front of the centre: S = X + lambda sigma (c - X) has depth
  // (1 - lambda sigma) D, so lambda sigma < 1 over the range; sigma grows with depth, so
  // the corners of [lambda_min, lambda_max] x [sigma(D_min), sigma(D_max)] decide.
  const double s_lo = range.sigma(depth.min_depth), s_hi = range.sigma(depth.max_depth);
  double worst = -std::numeric_limits<double>::infinity();
  for (double l : {range.min, range.max})
    for (double s : {s_lo, s_hi}) worst = std::max(worst, l * s);
  if (!(worst < 1.0 - kDegenerateTolerance))
    throw InputError(who + ": lambda range [" + num(range.min) + ", " + num(range.max) +
                     "] reaches the centre of projection (lambda sigma = " + num(worst) +
                     " >= 1); expected every surface point in front of the camera");
}

double VisualSurface::sigma(double tau) const {
  const double d = camera_.depth(feature_.point(tau));
  return d > 0 ? 1.0 - camera_.focalLength() / d : 0.0;
}

Vec3 VisualSurface::worldPoint(double tau, double lambda) const {
  const Vec3 X = feature_.point(tau);
  return X + lambda * sigma(tau) * (camera_.centre() - X);
}

Vec3 VisualSurface::point(double tau, double lambda) const {
  return fromWorld(worldPoint(tau, lambda));
}

ImageCoords VisualSurface::image(double tau) const {
  return camera_.project(feature_.point(tau)).image;
}

GeneratingLine VisualSurface::generatingLine(double tau) const {
  GeneratingLine g;
  g.tau = tau;
  const Vec3 X = feature_.point(tau);
  g.origin = fromWorld(X);
  g.direction = (camera_.centre() - X).normalized();
  g.image_point = point(tau, 1.0);
  g.start = point(tau, lambdaMin());
  g.end = point(tau, lambdaMax());
  return g;
}

Vec3 VisualSurface::boundaryPoint(Boundary which, double t) const {
  const double tau = tauMin() + t * (tauMax() - tauMin());
  const double lambda = lambdaMin() + t * (lambdaMax() - lambdaMin());
  switch (which) {
    case Boundary::kLambdaMin:
      return point(tau, lambdaMin());
    case Boundary::kLambdaMax:
      return point(tau, lambdaMax());
    case Boundary::kTauMin:
      return point(tauMin(), lambda);
    case Boundary::kTauMax:
      return point(tauMax(), lambda);
  }
  return point(tau, lambda);
}

std::vector<Vec3> VisualSurface::boundaryPolyline(Boundary which, int samples) const {
  if (samples < 1)
    throw InputError("boundary samples: expected at least 1, got " + std::to_string(samples));
  int n = samples;
  const bool along_tau = which == Boundary::kLambdaMin || which == Boundary::kLambdaMax;
  if (const PolylineFeature* p = feature_.polyline(); p && along_tau) n *= p->pieceCount();
  std::vector<Vec3> out;
  out.reserve(n + 1);
  for (int i = 0; i <= n; ++i) out.push_back(boundaryPoint(which, i == n ? 1.0 : double(i) / n));
  return out;
}

std::optional<Vec3> VisualSurface::normal(double tau, double /*lambda*/) const {
  const Vec3 ray = feature_.point(tau) - camera_.centre();
  const Vec3 xt = feature_.derivative(tau);
  const Vec3 n = ray.cross(xt);
  if (!(n.norm() > kDegenerateTolerance * ray.norm() * xt.norm())) return std::nullopt;
  return n.normalized();
}

double VisualSurface::lambdaOfDepth(double tau, double depth) const {
  const double d = camera_.depth(feature_.point(tau));
  const detail::LambdaRange range = detail::lambdaRange(options_, camera_);
  return range.lambdaOf(1.0 - depth / d, range.sigma(d));
}

SideWitness VisualSurface::witness(const Vec3& q) const {
  SideWitness out;
  const Vec3 qw = toWorld(q);
  const Projection proj = camera_.project(qw);
  out.status = proj.status;
  if (!proj.ok()) return out;
  const Vec2 qi(proj.image.xi, proj.image.xj);
  const detail::LambdaRange range = detail::lambdaRange(options_, camera_);
  if (const EllipseArcFeature* e = feature_.ellipseArc()) {
    const detail::EllipseCone cone(*e, camera_.centre());
    // Scale the conic's implicit function to unit image-plane gradient at the arc's
    // mid-point, with the sign of the surface normal there.
    const double mid = 0.5 * (tauMin() + tauMax());
    const Vec3 d_mid = worldPoint(mid, 1.0) - camera_.centre();
    const Vec3 grad = cone.gradient(d_mid);
    const double grad_img = Vec2(grad.dot(camera_.axisI()), grad.dot(camera_.axisJ())).norm();
    const std::optional<Vec3> n_mid = normal(mid, 0.0);
    const double sign = n_mid && grad.dot(*n_mid) < 0 ? -1.0 : 1.0;
    const Vec3 d = camera_.imagePoint(proj.image) - camera_.centre();
    out.value = sign * cone.value(d) / grad_img;
    bool forward = false;
    const double tau = cone.tauOf(d, &forward);
    out.in_tau_range = forward && tau <= tauMax() + kDegenerateTolerance;
    if (out.in_tau_range) {
      out.tau = std::min(tau, tauMax());
    } else {
      // Clamp to the nearer end of the arc, measured around the circle.
      const double past_end = tau - tauMax(), before_start = tauMin() + kTwoPi - tau;
      out.tau = past_end <= before_start ? tauMax() : tauMin();
    }
  } else {
    std::vector<double> depths;
    const std::vector<Vec2> image =
        imageVertices(detail::straightPieces(feature_, camera_, range), feature_, camera_, &depths);
    out.value = detail::imagePolylineWitness(image, depths, qi, &out.tau, &out.in_tau_range);
  }
  out.lambda = lambdaOfDepth(out.tau, camera_.depth(qw));
  out.in_lambda_range = range.contains(out.lambda);
  return out;
}

ImageCurveDistance VisualSurface::imageDistance(const Vec2& image_xy) const {
  ImageCurveDistance out;
  if (feature_.kind() == FeatureCurve::Kind::kEllipseArc) {
    auto dist2 = [&](double tau) {
      const ImageCoords ic = image(tau);
      return (Vec2(ic.xi, ic.xj) - image_xy).squaredNorm();
    };
    const int samples =
        std::max(64, static_cast<int>(std::ceil(512 * (tauMax() - tauMin()) / kTwoPi)));
    const detail::Minimum1d m = detail::minimizeSampled(dist2, tauMin(), tauMax(), samples);
    out.distance = std::sqrt(m.f);
    out.tau = m.t;
    return out;
  }
  const detail::LambdaRange range = detail::lambdaRange(options_, camera_);
  std::vector<double> depths;
  const std::vector<Vec2> image =
      imageVertices(detail::straightPieces(feature_, camera_, range), feature_, camera_, &depths);
  out.distance = detail::imagePolylineDistance(image, depths, image_xy, &out.tau);
  return out;
}

bool VisualSurface::inFieldOfView(double tau) const {
  return camera_.inFieldOfView(feature_.point(tau));
}

bool VisualSurface::inBand(const Vec3& q, double visual_px) const {
  requireVisualPx(visual_px);
  const Vec3 qw = toWorld(q);
  const Projection proj = camera_.project(qw);
  if (!proj.ok()) return false;
  const double eps = visual_px * camera_.sensor().pixel_width;
  const ImageCurveDistance near = imageDistance(Vec2(proj.image.xi, proj.image.xj));
  if (near.distance > eps) return false;
  // Clip along the generating line: S(tau*, lambda) has depth D - lambda (D - d_f).
  const double d = camera_.depth(feature_.point(near.tau));
  const double d_lo = d - lambdaMin() * (d - camera_.focalLength());
  const double d_hi = d - lambdaMax() * (d - camera_.focalLength());
  const double dq = camera_.depth(qw);
  return dq >= std::min(d_lo, d_hi) && dq <= std::max(d_lo, d_hi);
}

std::optional<double> VisualSurface::bandHalfWidth(const Vec3& q, double visual_px) const {
  requireVisualPx(visual_px);
  const double depth = camera_.depth(toWorld(q));
  if (!camera_.project(toWorld(q)).ok()) return std::nullopt;
  return visual_px * camera_.sensor().pixel_width * depth / camera_.focalLength();
}

VisualSurface VisualSurface::translated(const Vec3& t) const {
  requireFinite(t, "surface translation");
  VisualSurface out = *this;
  out.offset_ += t;
  return out;
}

}  // namespace viscon
