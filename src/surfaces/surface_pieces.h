// Private: the closed-form geometry behind VisualSurface, for one straight piece (a plane
// through the centre) and for an elliptical arc (a quadric cone with apex at the centre).
// All in world coordinates.
#pragma once

#include <vector>

#include "viscon/camera/camera.h"
#include "viscon/common/types.h"
#include "viscon/surfaces/ellipse_arc_feature.h"
#include "viscon/surfaces/feature_curve.h"
#include "viscon/surfaces/surface_options.h"

namespace viscon::detail {

/// A point on the projection ray of a feature point: Y = X(tau) + s (c - X(tau)).
struct RayPoint {
  double tau = 0;     ///< the piece's own parameter
  double lambda = 0;  ///< lambda = s / sigma(tau)
  double u = 0;       ///< line parameter, for intersections
  Vec3 point = Vec3::Zero();
  double distance = 0;  ///< for nearest-point queries
};

/// Conversion between the fraction s toward the centre and lambda: s = lambda sigma,
/// sigma = 1 - d_f / D(tau).
struct LambdaRange {
  double min = 0, max = 1;
  double df = 1;
  bool contains(double lambda) const;
  double sigma(double depth) const { return 1.0 - df / depth; }
  /// lambda of the point at fraction s on a generating line whose feature point has the
  /// given sigma (0 when sigma vanishes: the feature is on the image plane).
  double lambdaOf(double s, double sigma) const;
};

/// The nearest point to q of the generating segment of the feature point X (parameter
/// tau, given sigma): the points X + lambda sigma (c - X), lambda in the range.
RayPoint nearestOnGeneratingSegment(const Vec3& q, const Vec3& X, const Vec3& c, double sigma,
                                    const LambdaRange& range, double tau);

/// The surface of one straight piece a-b: planar, in the plane through c, a and b.
class SegmentPiece {
 public:
  SegmentPiece(const Vec3& a, const Vec3& b, const Camera& camera, const LambdaRange& range);

  double depth(double tau) const { return da_ + tau * (db_ - da_); }
  double sigma(double tau) const { return range_.sigma(depth(tau)); }
  Vec3 feature(double tau) const { return a_ + tau * (b_ - a_); }
  Vec3 point(double tau, double lambda) const;
  /// Un-normalised plane normal (a - c) x (b - a) = (X(tau) - c) x X_tau.
  const Vec3& planeNormal() const { return n_; }

  /// Coordinates of Y in the plane: Y - c = mu (a - c) + nu (b - a) after orthogonal
  /// projection onto the plane. On the cone, tau = nu / mu and s = 1 - mu.
  void planeCoords(const Vec3& Y, double* mu, double* nu) const;
  /// Crossings of p + u e, u in [u_min, u_max], with the piece's surface.
  std::vector<RayPoint> intersectLine(const Vec3& p, const Vec3& e, double u_min,
                                      double u_max) const;
  /// Nearest point of the piece's surface to q.
  RayPoint nearest(const Vec3& q) const;

 private:
  RayPoint nearestOnLambdaCurve(const Vec3& q, double lambda) const;

  Vec3 a_, b_, c_, n_;
  double da_, db_;
  LambdaRange range_;
};

/// The quadric cone through the centre c and the whole ellipse of an arc:
/// F(d) = d^T M d = 0 for d = Y - c, M = l_a l_a^T / a^2 + l_b l_b^T / b^2 - n n^T,
/// where l_a = ((c - o)·û) n + h û, l_b likewise with v̂, n = û x v̂ and h = n·(o - c).
/// F < 0 inside the cone. The ray from c along d meets the ellipse's plane at
/// c + (h / n·d) d, at polar angle tau = atan2(sign(n·d) l_b·d / b, sign(n·d) l_a·d / a).
class EllipseCone {
 public:
  EllipseCone(const EllipseArcFeature& arc, const Vec3& c);

  double value(const Vec3& d) const { return d.dot(m_ * d); }
  Vec3 gradient(const Vec3& d) const { return 2.0 * (m_ * d); }
  /// The polar angle of the ray along d on the ellipse, normalised into [tau_min,
  /// tau_min + 2 pi), and whether the ray meets the plane in front of c (forward).
  double tauOf(const Vec3& d, bool* forward) const;
  /// mu with Y - c = mu (X(tau) - c) for a point Y of the cone (Y - c = d).
  double muOf(const Vec3& d) const { return n_.dot(d) / h_; }
  /// Roots u of F(p - c + u e) = 0 (zero, one or two, ascending).
  std::vector<double> lineRoots(const Vec3& p, const Vec3& e) const;

 private:
  Mat3 m_;
  Vec3 c_, n_, la_, lb_;
  double h_, a_, b_, tau_min_;
};

/// The lambda range of `options` for `camera`.
LambdaRange lambdaRange(const SurfaceOptions& options, const Camera& camera);

/// The straight pieces of a segment (one) or polyline feature; empty for an arc.
std::vector<SegmentPiece> straightPieces(const FeatureCurve& feature, const Camera& camera,
                                         const LambdaRange& range);

/// Signed distance in the image plane from p to the polyline through `image` (image
/// coordinates of the feature's vertices, at least two) whose first and last pieces are
/// extended to infinity; positive to the right of the direction of increasing tau. Sets
/// *tau to the feature parameter of the nearest point of the finite polyline's closest
/// piece (perspective-correct, using the vertex depths) and *in_range to whether the
/// nearest point of the extended polyline lies on the finite one.
double imagePolylineWitness(const std::vector<Vec2>& image, const std::vector<double>& depths,
                            const Vec2& p, double* tau, bool* in_range);

/// Distance in the image plane from p to the finite image polyline, with the feature
/// parameter of the nearest point.
double imagePolylineDistance(const std::vector<Vec2>& image, const std::vector<double>& depths,
                             const Vec2& p, double* tau);

}  // namespace viscon::detail
