// Internal: the camera of a scene as the executor's vision sensor sees it — image offsets of
// configurations from a feature's image, and the visible projection rays at a given offset
// (the set where the sensed image of P̂ crosses the feature's image).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "viscon/camera/camera2d.h"
#include "viscon/geometry/box.h"
#include "viscon/geometry/polygon.h"
#include "viscon/geometry/ray_shooting.h"
#include "viscon/scene/scene.h"

namespace viscon::sim_detail {

/// The scene's planar camera and point features, in configuration coordinates (positions
/// of the robot frame's origin; P̂ is at q + p̂). Immutable; queries are thread-safe (plain
/// double geometry, no exact sets).
class ImageModel {
 public:
  /// Precondition: scene.camera is set (InputError otherwise).
  explicit ImageModel(const Scene& scene);

  /// Index of the feature called `name`, or −1.
  int feature(const std::string& name) const;
  /// X'_I(q + p̂) − X'_I(feature), in pixels; NaN when q + p̂ has no image.
  double offsetPx(int feature, const Vec2& q) const;
  /// X'_I(q + p̂) in metres on the image line; NaN unless q + p̂ is in the field of view.
  double image(const Vec2& q) const;
  /// dX'_I/ds of q + p̂ + s d at s = 0 (metres on the image line per configuration unit);
  /// NaN unless q + p̂ is in the field of view.
  double imageRate(const Vec2& q, const Vec2& d) const;
  /// One pixel on the image line, metres.
  double pixel() const { return camera_.sensor().pixel_width; }
  /// Unit direction, away from the camera, of the projection ray of image coordinate xi.
  Vec2 rayDirectionAt(double xi) const { return camera_.rayDirection(xi); }
  /// The camera centre in configuration coordinates (c − p̂).
  Vec2 centre() const { return camera_.centre() - p_hat_; }
  /// Unit direction, away from the camera, of the projection ray whose image is
  /// `offset_px` pixels from the feature's image.
  Vec2 rayDirection(int feature, double offset_px) const;
  /// That ray's visible part in configuration coordinates, as the planner builds a visual
  /// constraint surface (planning/planner.h CSpaceSurface): from just in front of the
  /// camera to where the ray first enters an obstacle's interior (beyond it P̂ would be
  /// hidden), clipped to the bounds. nullopt when nothing of it is inside the bounds.
  std::optional<Segment> raySegment(int feature, double offset_px) const;

 private:
  Camera2D camera_;
  Vec2 p_hat_ = Vec2::Zero();
  Box bounds_;
  double diagonal_ = 1.0;
  std::vector<Polygon> obstacles_;
  std::vector<std::string> names_;
  std::vector<double> image_;  // X'_I of each feature, metres
};

}  // namespace viscon::sim_detail
