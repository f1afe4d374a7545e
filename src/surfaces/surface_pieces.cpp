#include "surface_pieces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "minimize_1d.h"

namespace viscon::detail {

namespace {
constexpr double kParamTolerance = 1e-12;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Closest point parameter t in [0, 1] of the segment p0-p1 to q.
double closestOnSegment(const Vec3& q, const Vec3& p0, const Vec3& p1) {
  const Vec3 d = p1 - p0;
  const double len2 = d.squaredNorm();
  if (!(len2 > 0)) return 0.0;
  return std::clamp((q - p0).dot(d) / len2, 0.0, 1.0);
}
}  // namespace

bool LambdaRange::contains(double lambda) const {
  const double tol = kParamTolerance * std::max({1.0, std::abs(min), std::abs(max)});
  return lambda >= min - tol && lambda <= max + tol;
}

double LambdaRange::lambdaOf(double s, double sigma) const {
  // sigma = 0 means X = X': every lambda gives the same point, report lambda = 0.
  if (std::abs(sigma) < 1e-14) return 0.0;
  return s / sigma;
}

RayPoint nearestOnGeneratingSegment(const Vec3& q, const Vec3& X, const Vec3& c, double sigma,
                                    const LambdaRange& range, double tau) {
  const Vec3 toward = sigma * (c - X);
  const Vec3 p0 = X + range.min * toward;
  const Vec3 p1 = X + range.max * toward;
  const double t = closestOnSegment(q, p0, p1);
  RayPoint out;
  out.tau = tau;
  out.lambda = range.min + t * (range.max - range.min);
  out.point = p0 + t * (p1 - p0);
  out.distance = (q - out.point).norm();
  return out;
}

SegmentPiece::SegmentPiece(const Vec3& a, const Vec3& b, const Camera& camera,
                           const LambdaRange& range)
    : a_(a),
      b_(b),
      c_(camera.centre()),
      n_((a - camera.centre()).cross(b - a)),
      da_(camera.depth(a)),
      db_(camera.depth(b)),
      range_(range) {}

Vec3 SegmentPiece::point(double tau, double lambda) const {
  const Vec3 X = feature(tau);
  return X + lambda * sigma(tau) * (c_ - X);
}

void SegmentPiece::planeCoords(const Vec3& Y, double* mu, double* nu) const {
  const double n2 = n_.squaredNorm();
  const Vec3 d = Y - c_;
  *mu = d.cross(b_ - a_).dot(n_) / n2;
  *nu = (a_ - c_).cross(d).dot(n_) / n2;
}

std::vector<RayPoint> SegmentPiece::intersectLine(const Vec3& p, const Vec3& e, double u_min,
                                                  double u_max) const {
  const double denom = n_.dot(e);
  if (std::abs(denom) <= 1e-14 * n_.norm() * e.norm()) return {};
  double u = n_.dot(c_ - p) / denom;
  const double u_tol = kParamTolerance * std::max(1.0, std::abs(u));
  if (u < u_min - u_tol || u > u_max + u_tol) return {};
  u = std::clamp(u, u_min, u_max);
  const Vec3 Y = p + u * e;
  double mu = 0, nu = 0;
  planeCoords(Y, &mu, &nu);
  if (!(mu > 0)) return {};  // on the far side of the centre
  const double tau = nu / mu;
  if (tau < -kParamTolerance || tau > 1 + kParamTolerance) return {};
  RayPoint hit;
  hit.tau = std::clamp(tau, 0.0, 1.0);
  hit.lambda = range_.lambdaOf(1.0 - mu, sigma(hit.tau));
  if (!range_.contains(hit.lambda)) return {};
  hit.lambda = std::clamp(hit.lambda, range_.min, range_.max);
  hit.u = u;
  hit.point = Y;
  return {hit};
}

RayPoint SegmentPiece::nearestOnLambdaCurve(const Vec3& q, double lambda) const {
  RayPoint out;
  out.lambda = lambda;
  if (lambda == 0.0 || lambda == 1.0) {
    // The edge and its image are straight; the image is parametrised projectively:
    // image parameter t' <-> tau = t' D_a / (D_b (1 - t') + t' D_a).
    const Vec3 p0 = point(0.0, lambda), p1 = point(1.0, lambda);
    const double t = closestOnSegment(q, p0, p1);
    out.tau = lambda == 0.0 ? t : t * da_ / (db_ * (1 - t) + t * da_);
    out.point = p0 + t * (p1 - p0);
  } else {
    auto dist2 = [&](double tau) { return (q - point(tau, lambda)).squaredNorm(); };
    const Minimum1d m = minimizeSampled(dist2, 0.0, 1.0, 64);
    out.tau = m.t;
    out.point = point(m.t, lambda);
  }
  out.distance = (q - out.point).norm();
  return out;
}

RayPoint SegmentPiece::nearest(const Vec3& q) const {
  // Inside the planar region the answer is the orthogonal projection onto the plane.
  const Vec3 qp = q - (n_.dot(q - c_) / n_.squaredNorm()) * n_;
  double mu = 0, nu = 0;
  planeCoords(qp, &mu, &nu);
  if (mu > 0) {
    const double tau = nu / mu;
    if (tau >= 0.0 && tau <= 1.0) {
      const double lambda = range_.lambdaOf(1.0 - mu, sigma(tau));
      if (lambda >= range_.min && lambda <= range_.max) {
        RayPoint out;
        out.tau = tau;
        out.lambda = lambda;
        out.point = qp;
        out.distance = (q - qp).norm();
        return out;
      }
    }
  }
  // Otherwise it lies on one of the four bounding curves.
  RayPoint best = nearestOnGeneratingSegment(q, a_, c_, sigma(0.0), range_, 0.0);
  for (const RayPoint& candidate :
       {nearestOnGeneratingSegment(q, b_, c_, sigma(1.0), range_, 1.0),
        nearestOnLambdaCurve(q, range_.min), nearestOnLambdaCurve(q, range_.max)})
    if (candidate.distance < best.distance) best = candidate;
  return best;
}

EllipseCone::EllipseCone(const EllipseArcFeature& arc, const Vec3& c) : c_(c) {
  a_ = arc.axisU().norm();
  b_ = arc.axisV().norm();
  const Vec3 uh = arc.axisU() / a_, vh = arc.axisV() / b_;
  n_ = uh.cross(vh);
  h_ = n_.dot(arc.centre() - c);
  la_ = (c - arc.centre()).dot(uh) * n_ + h_ * uh;
  lb_ = (c - arc.centre()).dot(vh) * n_ + h_ * vh;
  // Divided by h^2 so that M is dimensionless and of order one.
  m_ = (la_ * la_.transpose() / (a_ * a_) + lb_ * lb_.transpose() / (b_ * b_) -
        n_ * n_.transpose()) /
       (h_ * h_);
  tau_min_ = arc.tauMin();
}

double EllipseCone::tauOf(const Vec3& d, bool* forward) const {
  const double g = n_.dot(d);
  const double sg = g >= 0 ? 1.0 : -1.0;
  *forward = g * h_ > 0;
  const double raw = std::atan2(sg * lb_.dot(d) / b_, sg * la_.dot(d) / a_);
  double t = std::fmod(raw - tau_min_, kTwoPi);
  if (t < 0) t += kTwoPi;
  return tau_min_ + t;
}

std::vector<double> EllipseCone::lineRoots(const Vec3& p, const Vec3& e) const {
  const Vec3 d0 = p - c_;
  const double A = e.dot(m_ * e);
  const double B = e.dot(m_ * d0);
  const double C = d0.dot(m_ * d0);
  const double scale = m_.norm() * e.squaredNorm();
  if (std::abs(A) <= 1e-13 * scale) {
    if (B == 0.0) return {};
    return {-C / (2 * B)};
  }
  const double disc = B * B - A * C;
  if (disc < 0) return {};
  const double q = -(B + std::copysign(std::sqrt(disc), B));
  if (q == 0.0) return {0.0};
  double u1 = q / A, u2 = C / q;
  if (u1 > u2) std::swap(u1, u2);
  return {u1, u2};
}

LambdaRange lambdaRange(const SurfaceOptions& options, const Camera& camera) {
  return LambdaRange{options.lambda_min, options.lambda_max, camera.focalLength()};
}

std::vector<SegmentPiece> straightPieces(const FeatureCurve& feature, const Camera& camera,
                                         const LambdaRange& range) {
  std::vector<SegmentPiece> pieces;
  if (const SegmentFeature* s = feature.segment()) {
    pieces.emplace_back(s->start(), s->end(), camera, range);
  } else if (const PolylineFeature* p = feature.polyline()) {
    pieces.reserve(p->points().size() - 1);
    for (std::size_t i = 0; i + 1 < p->points().size(); ++i)
      pieces.emplace_back(p->points()[i], p->points()[i + 1], camera, range);
  }
  return pieces;
}

namespace {

// tau on a straight piece from the parameter t of its image (perspective-correct).
double pieceTau(double t, double d0, double d1) {
  return t * d0 / (d1 * (1 - t) + t * d0);
}

Vec2 rightNormal(const Vec2& d) {
  return Vec2(d.y(), -d.x()).normalized();
}

}  // namespace

double imagePolylineWitness(const std::vector<Vec2>& image, const std::vector<double>& depths,
                            const Vec2& p, double* tau, bool* in_range) {
  const int pieces = static_cast<int>(image.size()) - 1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int best_k = 0;
  double best_t = 0, best_dist = kInf;
  for (int k = 0; k < pieces; ++k) {
    const Vec2 d = image[k + 1] - image[k];
    const double lo = k == 0 ? -kInf : 0.0, hi = k == pieces - 1 ? kInf : 1.0;
    const double t = std::clamp((p - image[k]).dot(d) / d.squaredNorm(), lo, hi);
    const double dist = (p - (image[k] + t * d)).norm();
    if (dist < best_dist) {
      best_dist = dist;
      best_k = k;
      best_t = t;
    }
  }
  const Vec2 d = image[best_k + 1] - image[best_k];
  *in_range = best_t >= 0.0 && best_t <= 1.0;
  *tau = best_k + pieceTau(std::clamp(best_t, 0.0, 1.0), depths[best_k], depths[best_k + 1]);
  // A nearest point at an interior vertex takes its side from the sum of the two pieces'
  // normals (the angle-weighted pseudo-normal), which keeps the sign continuous.
  int vertex = -1;
  if (best_t <= 0.0 && best_k > 0) vertex = best_k;
  if (best_t >= 1.0 && best_k < pieces - 1) vertex = best_k + 1;
  if (vertex < 0) return cross2(p - image[best_k], d) / d.norm();
  const Vec2 pseudo = rightNormal(image[vertex] - image[vertex - 1]) +
                      rightNormal(image[vertex + 1] - image[vertex]);
  const double side = (p - image[vertex]).dot(pseudo);
  return side > 0 ? best_dist : side < 0 ? -best_dist : 0.0;
}

double imagePolylineDistance(const std::vector<Vec2>& image, const std::vector<double>& depths,
                             const Vec2& p, double* tau) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < image.size(); ++k) {
    const Vec2 d = image[k + 1] - image[k];
    const double t = std::clamp((p - image[k]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double dist = (p - (image[k] + t * d)).norm();
    if (dist < best) {
      best = dist;
      *tau = static_cast<double>(k) + pieceTau(t, depths[k], depths[k + 1]);
    }
  }
  return best;
}

}  // namespace viscon::detail
