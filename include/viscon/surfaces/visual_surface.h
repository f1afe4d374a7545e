// The visual constraint surface of paper eq. (2) for a 3-D camera.
#pragma once

#include <optional>
#include <vector>

#include "viscon/camera/camera.h"
#include "viscon/common/types.h"
#include "viscon/surfaces/feature_curve.h"
#include "viscon/surfaces/surface_options.h"
#include "viscon/surfaces/surface_results.h"

namespace viscon {

/// A visual constraint surface (paper §2, eq. 2; DESIGN §3):
///   S(tau, lambda) = X(tau) + lambda (X'(tau) - X(tau)),
/// for the feature curve X(tau), tau in [tauMin, tauMax], its 3-D image point X'(tau)
/// (Camera::imagePoint of its projection) and lambda in the options' range (default
/// [0, 1]: from the feature to its image). Each generating line (fixed tau) lies on the
/// projection ray through the centre c: with D(tau) the depth of X(tau) and
/// sigma(tau) = 1 - d_f / D(tau), X' - X = sigma (c - X), so S(tau, lambda) is the point
/// a fraction lambda sigma of the way from X toward c. The surface is bounded by four
/// curves (Boundary): lambda = lambda_min (the edge), lambda = lambda_max (its image),
/// and the generating lines at tauMin and tauMax.
///
/// Every feature point must have an image (depth > 0) and the lambda range must stay in
/// front of the centre; both are checked at construction (InputError).
///
/// The surface may carry a translation `offset()`: then every point it returns and every
/// query point it takes is offset() + (the world point). translated() and
/// configurationSpace() build such surfaces; the camera and feature stay in world
/// coordinates. An immutable value; all queries are const and thread-safe.
class VisualSurface {
 public:
  /// The four bounding curves.
  enum class Boundary { kLambdaMin, kLambdaMax, kTauMin, kTauMax };

  /// Throws InputError (naming options.name and the feature) when a feature point is at or
  /// behind the centre of projection, when a straight piece is seen end-on (its line
  /// passes through c), when an arc's plane passes through c, when the options are invalid
  /// or when the lambda range reaches the centre.
  VisualSurface(const Camera& camera, FeatureCurve feature, SurfaceOptions options = {});

  const Camera& camera() const { return camera_; }
  const FeatureCurve& feature() const { return feature_; }
  const SurfaceOptions& options() const { return options_; }
  double tauMin() const { return feature_.tauMin(); }
  double tauMax() const { return feature_.tauMax(); }
  double lambdaMin() const { return options_.lambda_min; }
  double lambdaMax() const { return options_.lambda_max; }
  /// The translation applied to the world surface (zero unless translated).
  const Vec3& offset() const { return offset_; }

  /// S(tau, lambda) of eq. (2) plus offset(). Evaluates outside the ranges too.
  Vec3 point(double tau, double lambda) const;
  /// X(tau) + offset() (lambda = 0).
  Vec3 featurePoint(double tau) const { return point(tau, 0.0); }
  /// X'(tau) + offset() (lambda = 1), the image point of the feature.
  Vec3 imagePoint(double tau) const { return point(tau, 1.0); }
  /// Image coordinates (X'_I, X'_J, X'_K) of X(tau), eq. (1).
  ImageCoords image(double tau) const;
  /// sigma(tau) = 1 - d_f / D(tau): S(tau, lambda) = X + lambda sigma (c - X).
  double sigma(double tau) const;

  /// The generating line at tau (offset applied).
  GeneratingLine generatingLine(double tau) const;

  /// A point of a bounding curve for t in [0, 1]: kLambdaMin / kLambdaMax at
  /// tau = tauMin + t (tauMax - tauMin); kTauMin / kTauMax at
  /// lambda = lambda_min + t (lambda_max - lambda_min).
  Vec3 boundaryPoint(Boundary which, double t) const;
  /// A bounding curve sampled as a polyline from t = 0 to t = 1: `samples` + 1 points,
  /// samples >= 1 (InputError otherwise). For a polyline feature the lambda curves get
  /// `samples` intervals per piece, so every vertex is a sample.
  std::vector<Vec3> boundaryPolyline(Boundary which, int samples) const;

  /// Unit normal n(tau) = (X(tau) - c) x X_tau(tau) / |.|, constant along a generating line
  /// (the surface is a cone with apex c), so lambda does not change it. It equals
  /// S_tau x S_lambda / |.| wherever sigma > 0 (feature beyond the image plane). nullopt
  /// where X_tau is parallel to the projection ray (the image curve has a cusp).
  std::optional<Vec3> normal(double tau, double lambda) const;

  /// The point of the surface (tau and lambda in range) nearest to q, metres. Segment
  /// features: orthogonal projection onto the plane of (c, a, b) when it falls inside,
  /// otherwise the nearest point of the boundary (closed form for lambda in {0, 1}).
  /// Polylines: the best piece. Arcs: dense sampling of tau (512 per turn) with
  /// golden-section refinement of every local minimum; for fixed tau the nearest point of
  /// the generating segment is closed form.
  SurfacePoint nearestPoint(const Vec3& q) const;

  /// Signed-side witness of q (a smooth event function for guarded motions, DESIGN §4).
  /// With q' the image of q (image-plane coordinates): segment features, the signed
  /// distance from q' to the image line of the edge; polylines, the signed distance to the
  /// image polyline with its first and last pieces extended to infinity (Lipschitz; sign
  /// from the angle-weighted pseudo-normal at vertices; the image polyline must be
  /// simple); arcs, the implicit function of the image conic of the whole ellipse, scaled
  /// to unit image-plane gradient at the arc's mid-point. Zero exactly when q' lies on the
  /// image of the supporting curve; positive on the side n(tau) points to. Whether a zero is
  /// on the curve itself (not its extension) is in_tau_range; whether q is then on S is
  /// in_lambda_range. A q without an image gets a status, never a NaN.
  SideWitness witness(const Vec3& q) const;

  /// The distance in the image plane from image coordinates (X'_I, X'_J) to the image
  /// curve X'(tau), tau in range (image-plane metres).
  ImageCurveDistance imageDistance(const Vec2& image_xy) const;

  /// The crossings of the segment p0 + u (p1 - p0), u in [0, 1], with the surface (tau and
  /// lambda in range), sorted by u. Closed form: the plane of each straight piece, the
  /// quadratic of the quadric cone for arcs. A segment lying in the surface (tangent
  /// contact along a line) yields no hits; use nearestPoint.
  std::vector<SurfaceHit> intersectSegment(const Vec3& p0, const Vec3& p1) const;
  /// The crossings of the ray origin + u direction, u >= 0 (direction non-zero,
  /// InputError otherwise), sorted by u.
  std::vector<SurfaceHit> intersectRay(const Vec3& origin, const Vec3& direction) const;

  /// True when the feature point X(tau) has its image on the sensor.
  bool inFieldOfView(double tau) const;

  /// Sensing-resolution band (DESIGN §3): q is in the band when it has an image, the image
  /// lies within visual_px · pixel_width (image-plane metres) of the image curve, and its
  /// depth lies between the depths of S(tau*, lambda_min) and S(tau*, lambda_max), tau* the
  /// nearest image-curve point. visual_px >= 0 (InputError otherwise).
  bool inBand(const Vec3& q, double visual_px) const;
  /// Half-width of the band parallel to the image plane at q's depth D:
  /// visual_px · pixel_width · D / d_f, metres; nullopt when q has no image.
  std::optional<double> bandHalfWidth(const Vec3& q, double visual_px) const;

  /// The same surface translated by t: point() returns S + offset() + t.
  VisualSurface translated(const Vec3& t) const;
  /// Configuration-space image for a translating robot whose distinguished point P̂ sits
  /// at p_hat in the robot frame: configuration q (robot frame origin) puts P̂ on S iff
  /// q + p_hat is on S, so the C-space surface is S translated by -p_hat.
  VisualSurface configurationSpace(const Vec3& p_hat) const { return translated(-p_hat); }

 private:
  Vec3 worldPoint(double tau, double lambda) const;
  Vec3 toWorld(const Vec3& q) const { return q - offset_; }
  Vec3 fromWorld(const Vec3& p) const { return p + offset_; }
  double lambdaOfDepth(double tau, double depth) const;
  void validate() const;

  Camera camera_;
  FeatureCurve feature_;
  SurfaceOptions options_;
  Vec3 offset_ = Vec3::Zero();
};

}  // namespace viscon
