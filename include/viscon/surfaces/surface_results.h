// What the queries of a 3-D visual constraint surface return.
#pragma once

#include "viscon/camera/image_point.h"
#include "viscon/common/types.h"

namespace viscon {

/// The generating line of a surface at one tau (paper §2): the segment of the projection
/// ray through X(tau) and the centre c that the surface's lambda range covers.
/// All of its points have the same image, image_point.
struct GeneratingLine {
  double tau = 0;
  Vec3 origin = Vec3::Zero();       ///< X(tau) (lambda = 0), metres
  Vec3 direction = Vec3::Zero();    ///< unit vector from X(tau) toward the centre c
  Vec3 image_point = Vec3::Zero();  ///< X'(tau) (lambda = 1)
  Vec3 start = Vec3::Zero();        ///< S(tau, lambda_min)
  Vec3 end = Vec3::Zero();          ///< S(tau, lambda_max)
};

/// A point of the surface: S(tau, lambda) and its distance to a query point.
struct SurfacePoint {
  double tau = 0;
  double lambda = 0;
  Vec3 point = Vec3::Zero();  ///< S(tau, lambda), metres
  double distance = 0;        ///< |q - point|, metres
};

/// One crossing of a segment or ray with the surface.
struct SurfaceHit {
  double tau = 0;
  double lambda = 0;
  double u = 0;               ///< parameter along the segment (0..1) or ray (>= 0)
  Vec3 point = Vec3::Zero();  ///< the crossing point, = S(tau, lambda), metres
};

/// The signed-side witness of a point q (see VisualSurface::witness).
struct SideWitness {
  /// kOk when q has an image; otherwise q is at or behind the centre, the other fields are
  /// zero / false and value must not be used.
  ProjectionStatus status = ProjectionStatus::kAtCentre;
  /// Signed value, image-plane metres near the image curve; zero exactly when the image of
  /// q lies on the image of the supporting curve; positive on the side the surface normal
  /// points to.
  double value = 0;
  /// tau of the generating line the witness refers to (the image-curve point near q'),
  /// clamped to [tauMin, tauMax].
  double tau = 0;
  /// lambda of q on that generating line, from its depth: q has the depth of S(tau, lambda).
  double lambda = 0;
  /// True when the unclamped tau lies on the feature (not on its extension): a zero of
  /// value with in_tau_range means q' is on the image curve itself.
  bool in_tau_range = false;
  /// True when lambda lies in the surface's lambda range.
  bool in_lambda_range = false;

  bool ok() const { return status == ProjectionStatus::kOk; }
  /// True when a zero of value here is a point of the surface S itself.
  bool onSurfaceSide() const { return ok() && in_tau_range && in_lambda_range; }
};

/// The distance from an image point to the image curve X'(tau), both in image-plane
/// coordinates (X'_I, X'_J).
struct ImageCurveDistance {
  double distance = 0;  ///< image-plane metres
  double tau = 0;       ///< tau of the nearest image-curve point
};

}  // namespace viscon
