// VisualSurface: nearest points and segment / ray intersections.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "minimize_1d.h"
#include "surface_pieces.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/surfaces/visual_surface.h"

namespace viscon {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kParamTolerance = 1e-12;

// Samples of tau for the arc searches: 512 per turn, at least 64.
int arcSamples(const VisualSurface& s) {
  return std::max(64, static_cast<int>(std::ceil(512 * (s.tauMax() - s.tauMin()) / kTwoPi)));
}

// Crossings of the world line p + u e, u in [u_min, u_max], in world coordinates.
std::vector<SurfaceHit> intersectWorldLine(const VisualSurface& s, const Vec3& p, const Vec3& e,
                                           double u_min, double u_max) {
  const Camera& camera = s.camera();
  const detail::LambdaRange range = detail::lambdaRange(s.options(), camera);
  std::vector<SurfaceHit> hits;
  if (const EllipseArcFeature* arc = s.feature().ellipseArc()) {
    const detail::EllipseCone cone(*arc, camera.centre());
    for (double u : cone.lineRoots(p, e)) {
      const double u_tol = kParamTolerance * std::max(1.0, std::abs(u));
      if (u < u_min - u_tol || u > u_max + u_tol) continue;
      u = std::clamp(u, u_min, u_max);
      const Vec3 Y = p + u * e;
      const Vec3 d = Y - camera.centre();
      const double mu = cone.muOf(d);
      if (!(mu > 0)) continue;  // the other nappe, behind the centre
      bool forward = false;
      double tau = cone.tauOf(d, &forward);
      const double tau_tol = kParamTolerance * kTwoPi;
      if (tau > s.tauMax() + tau_tol) {
        if (tau < s.tauMin() + kTwoPi - tau_tol) continue;
        tau = s.tauMin();  // just before the start, wrapped around
      }
      tau = std::min(tau, s.tauMax());
      const double lambda = range.lambdaOf(1.0 - mu, s.sigma(tau));
      if (!range.contains(lambda)) continue;
      hits.push_back({tau, std::clamp(lambda, range.min, range.max), u, Y});
    }
  } else {
    const std::vector<detail::SegmentPiece> pieces =
        detail::straightPieces(s.feature(), camera, range);
    for (std::size_t i = 0; i < pieces.size(); ++i)
      for (const detail::RayPoint& r : pieces[i].intersectLine(p, e, u_min, u_max))
        hits.push_back({r.tau + static_cast<double>(i), r.lambda, r.u, r.point});
  }
  std::sort(hits.begin(), hits.end(),
            [](const SurfaceHit& a, const SurfaceHit& b) { return a.u < b.u; });
  // A crossing on the generating line of a polyline's interior vertex is found by both
  // pieces (and a tangent root of the cone may come twice): keep one.
  std::vector<SurfaceHit> unique;
  for (const SurfaceHit& h : hits) {
    if (!unique.empty() &&
        std::abs(h.u - unique.back().u) <= 1e-10 * std::max(1.0, std::abs(h.u)) &&
        std::abs(h.tau - unique.back().tau) <= 1e-8 * (1 + std::abs(h.tau)))
      continue;
    unique.push_back(h);
  }
  return unique;
}

}  // namespace

SurfacePoint VisualSurface::nearestPoint(const Vec3& q) const {
  const Vec3 qw = toWorld(q);
  const detail::LambdaRange range = detail::lambdaRange(options_, camera_);
  detail::RayPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  if (feature_.kind() == FeatureCurve::Kind::kEllipseArc) {
    // For fixed tau the nearest point of the generating segment is closed form; search tau.
    auto at = [&](double tau) {
      return detail::nearestOnGeneratingSegment(qw, feature_.point(tau), camera_.centre(),
                                                sigma(tau), range, tau);
    };
    auto dist2 = [&](double tau) {
      const double d = at(tau).distance;
      return d * d;
    };
    best = at(detail::minimizeSampled(dist2, tauMin(), tauMax(), arcSamples(*this)).t);
  } else {
    const std::vector<detail::SegmentPiece> pieces =
        detail::straightPieces(feature_, camera_, range);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      detail::RayPoint r = pieces[i].nearest(qw);
      r.tau += static_cast<double>(i);
      if (r.distance < best.distance) best = r;
    }
  }
  return SurfacePoint{best.tau, best.lambda, fromWorld(best.point), best.distance};
}

std::vector<SurfaceHit> VisualSurface::intersectSegment(const Vec3& p0, const Vec3& p1) const {
  requireFinite(p0, "segment start");
  requireFinite(p1, "segment end");
  std::vector<SurfaceHit> hits = intersectWorldLine(*this, toWorld(p0), p1 - p0, 0.0, 1.0);
  for (SurfaceHit& h : hits) h.point = fromWorld(h.point);
  return hits;
}

std::vector<SurfaceHit> VisualSurface::intersectRay(const Vec3& origin,
                                                    const Vec3& direction) const {
  requireFinite(origin, "ray origin");
  requireFinite(direction, "ray direction");
  if (!(direction.norm() > 0))
    throw InputError("ray direction: expected a non-zero vector, got " + format(direction));
  std::vector<SurfaceHit> hits = intersectWorldLine(*this, toWorld(origin), direction, 0.0,
                                                    std::numeric_limits<double>::infinity());
  for (SurfaceHit& h : hits) h.point = fromWorld(h.point);
  return hits;
}

}  // namespace viscon
