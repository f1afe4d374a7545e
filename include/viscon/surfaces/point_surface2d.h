// The visual constraint surface of a point feature in a planar world (paper Fig. 3).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "viscon/camera/camera2d.h"
#include "viscon/camera/image_point.h"
#include "viscon/common/types.h"
#include "viscon/surfaces/surface_options.h"

namespace viscon {

/// The generating line of a planar point surface: the part of the projection ray through
/// A and the centre c covered by the lambda range.
struct GeneratingLine2D {
  Vec2 origin = Vec2::Zero();       ///< A (lambda = 0), metres
  Vec2 direction = Vec2::Zero();    ///< unit vector from A toward c
  Vec2 image_point = Vec2::Zero();  ///< A' (lambda = 1)
  Vec2 start = Vec2::Zero();        ///< S(lambda_min)
  Vec2 end = Vec2::Zero();          ///< S(lambda_max)
};

/// The point of a planar surface nearest to a query point.
struct SurfacePoint2D {
  double lambda = 0;
  Vec2 point = Vec2::Zero();  ///< S(lambda)
  double distance = 0;        ///< metres
};

/// A crossing of a segment or ray with a planar surface.
struct SurfaceHit2D {
  double lambda = 0;
  double u = 0;               ///< parameter along the segment (0..1) or ray (>= 0)
  Vec2 point = Vec2::Zero();  ///< S(lambda)
};

/// The signed-side witness of a planar point (see PointSurface2D::witness).
struct SideWitness2D {
  /// kOk when q has an image; otherwise value is 0 and must not be used.
  ProjectionStatus status = ProjectionStatus::kAtCentre;
  double value = 0;   ///< X'_I(q) - X'_I(A), image-line metres
  double lambda = 0;  ///< lambda of q's depth on the generating line
  bool in_lambda_range = false;
  bool ok() const { return status == ProjectionStatus::kOk; }
};

/// The visual constraint surface of a point feature A seen by a Camera2D (DESIGN §3): in
/// a plane a point generates a surface that is one segment of its projection ray,
///   S(lambda) = A + lambda (A' - A),   lambda in [lambda_min, lambda_max],
/// A' the image point of A (default range [0, 1]: from A to A'; lambda > 1 toward the
/// centre). With sigma = 1 - d_f / D(A), A' - A = sigma (c - A). A must be in front of the
/// centre and the lambda range must not reach it (InputError).
///
/// As VisualSurface, it may carry a translation offset(): returned points and query points
/// are offset() + world points; configurationSpace() gives the C-space surface of a
/// translating robot. An immutable value.
class PointSurface2D {
 public:
  PointSurface2D(const Camera2D& camera, const Vec2& feature, SurfaceOptions options = {});

  const Camera2D& camera() const { return camera_; }
  const SurfaceOptions& options() const { return options_; }
  double lambdaMin() const { return options_.lambda_min; }
  double lambdaMax() const { return options_.lambda_max; }
  const Vec2& offset() const { return offset_; }
  /// A + offset().
  Vec2 feature() const { return a_ + offset_; }
  /// A' + offset().
  Vec2 imagePoint() const { return point(1.0); }
  /// Image coordinate X'_I(A), metres on the image line.
  double imageCoordinate() const { return image_.xi; }
  /// sigma = 1 - d_f / D(A).
  double sigma() const { return sigma_; }

  /// S(lambda) + offset(); evaluates outside the range too.
  Vec2 point(double lambda) const;
  GeneratingLine2D generatingLine() const;
  /// Unit normal of the ray, pointing to the side where witness() is positive (increasing
  /// X'_I): the direction toward c turned by -90 degrees.
  Vec2 normal() const;

  /// Nearest point of the segment S([lambda_min, lambda_max]) to q (closed form).
  SurfacePoint2D nearestPoint(const Vec2& q) const;

  /// w(q) = X'_I(q) - X'_I(A): smooth where q has an image, zero exactly on the projection
  /// ray through A (in front of the centre), positive on the side normal() points to.
  SideWitness2D witness(const Vec2& q) const;

  /// Crossing of the segment p0 + u (p1 - p0), u in [0, 1], with the surface (lambda in
  /// range). A segment along the ray (collinear) yields no crossing.
  std::optional<SurfaceHit2D> intersectSegment(const Vec2& p0, const Vec2& p1) const;
  /// Crossing of the ray origin + u direction, u >= 0 (direction non-zero).
  std::optional<SurfaceHit2D> intersectRay(const Vec2& origin, const Vec2& direction) const;

  /// Sensing-resolution band (DESIGN §3) as an exact region: the wedge between the
  /// projection rays through image coordinates X'_I(A) ± visual_px · pixel_width, clipped
  /// to depths between those of S(lambda_min) and S(lambda_max). Four vertices,
  /// counter-clockwise (two coincide when visual_px = 0).
  std::vector<Vec2> bandPolygon(double visual_px) const;
  /// True when q is inside bandPolygon(visual_px), boundary included: q has an image with
  /// |X'_I(q) - X'_I(A)| <= visual_px · pixel_width and a depth in that range.
  bool inBand(const Vec2& q, double visual_px) const;
  /// Half-width of the band at q's depth D parallel to the image line:
  /// visual_px · pixel_width · D / d_f, metres; nullopt when q has no image.
  std::optional<double> bandHalfWidth(const Vec2& q, double visual_px) const;

  /// Field of view (DESIGN §3). All points of a point surface share one image A', so the
  /// surface is either wholly inside the field of view (A' on the sensor) or wholly out.
  bool inFieldOfView() const;
  /// True when the whole band is in view: X'_I(A) ± visual_px · pixel_width on the sensor.
  bool bandInFieldOfView(double visual_px) const;

  /// The same surface translated by t.
  PointSurface2D translated(const Vec2& t) const;
  /// C-space image for a translating robot with distinguished point at p_hat in its
  /// frame: S translated by -p_hat (q puts P̂ on S iff q + p_hat is on S).
  PointSurface2D configurationSpace(const Vec2& p_hat) const { return translated(-p_hat); }

 private:
  double lambdaOfDepth(double depth) const;
  std::pair<double, double> depthRange() const;

  Camera2D camera_;
  Vec2 a_;
  SurfaceOptions options_;
  ImageCoords image_;
  double sigma_ = 0;
  Vec2 offset_ = Vec2::Zero();
};

}  // namespace viscon
