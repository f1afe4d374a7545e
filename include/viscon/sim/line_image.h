// The vision pipeline of a planar world (DESIGN §5): one row of a 2-D camera rendered as
// depth, intensity and the coverage of P̂'s marker; its edges (the qualitative structure),
// the image of P̂ and of the point features read from it; and a ray-casting renderer of the
// model world. The physics world renders the same LineImage with MuJoCo
// (viscon/physics/planar_world.h), so both renderers feed one extraction.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "viscon/camera/camera2d.h"
#include "viscon/geometry/ray_shooting.h"
#include "viscon/scene/scene.h"

namespace viscon {

/// One image row: pixel i is centred at pixel coordinate u = i (docs/camera.md).
struct LineImage {
  /// Depth of the surface seen, along the optical axis (d_f − z of Camera2D::depth, the
  /// distance in front of the centre), metres; +infinity where nothing is seen.
  std::vector<float> depth;
  /// Grey level of what is seen, in [0, 1], averaged over the pixel (antialiased).
  std::vector<float> intensity;
  /// Fraction of the pixel covered by P̂'s marker, in [0, 1].
  std::vector<float> marker;

  int pixels() const { return static_cast<int>(depth.size()); }
  void resize(int n);
};

/// An edge of the image: where the visible surface changes.
struct LineEdge {
  enum Kind {
    kJump,    ///< depth discontinuity: an occluding vertex, or the end of what is seen
    kCrease,  ///< the surface turns (two faces of one obstacle meet, both seen)
  };
  double px = 0.0;  ///< sub-pixel image position
  Kind kind = kJump;
  /// kJump: the depth of the nearer side (where the occluding vertex lies), metres.
  double depth = 0.0;
};

/// What the pipeline reads from one LineImage.
struct LineReading {
  /// The image of P̂: the coverage-weighted centroid of the marker, pixels; nullopt when
  /// the marker covers less than a quarter of a pixel in all, or touches the image's ends.
  std::optional<double> marker_px;
  double marker_coverage = 0.0;  ///< total marker coverage, pixels
  /// The edges of the obstacles, ordered by px: the qualitative structure (DESIGN §5).
  /// Pixels covered by the marker are not read for edges.
  std::vector<LineEdge> edges;
};

/// Thresholds of the extraction.
struct LineReadingOptions {
  /// Marker coverage below this is noise (per pixel).
  double marker_threshold = 0.02;
  /// Two neighbouring hit points belong to different surfaces when their distance exceeds
  /// `jump_ratio` times the distance expected from the neighbours on both sides (and at
  /// least `jump_min` metres).
  double jump_ratio = 4.0;
  double jump_min = 1e-4;
  /// A run of hit points is one face while every point lies within this many metres per
  /// metre of depth of the line through the run's ends (split-and-merge).
  double line_tolerance = 2e-4;
  /// False: the marker only (LineReading::edges left empty), for frames read for P̂ alone.
  bool edges = true;
};

/// The extraction: the marker centroid; hit points from depth (Camera2D::unprojectAtDepth);
/// runs split at depth jumps and split-and-merge into straight faces; an edge between two
/// consecutive faces of one run at the intersection of their fitted lines (kCrease), and
/// at every jump between runs (kJump), located to sub-pixel by the intensity coverage of
/// the pixels between the two sides when their grey levels differ by ≥ 0.04, else at the
/// middle between the last near and the first far pixel (±0.5 px).
LineReading readLineImage(const Camera2D& camera, const LineImage& image,
                          const LineReadingOptions& options = {});

/// The image of a point feature measured in a reading: the edge nearest to `predicted_px`
/// (its image from the calibrated camera and the map) within `search_px`; nullopt when no
/// edge is there (the feature is hidden, for example by the robot).
std::optional<double> measureFeature(const LineReading& reading, double predicted_px,
                                     double search_px = 3.0);

/// The edges of the scene's obstacles in world coordinates, each polygon's in order.
std::vector<Segment> obstacleEdges(const Scene& scene);

/// The scene's camera (InputError without one).
Camera2D sceneCamera(const Scene& scene);

/// The model-world renderer: rays from the camera centre through `supersample` points of
/// every pixel, against the obstacles' edges (world coordinates) and P̂'s marker, a disc of
/// radius `marker_radius` around P̂. Grey level of an obstacle face: 0.25 + 0.6 |n · l| for
/// its normal n and a light direction l fixed to the camera (so faces of different
/// orientation differ). Immutable; render() is thread-safe.
class LineRenderer {
 public:
  LineRenderer(const Scene& scene, double marker_radius, int supersample = 8);
  /// Renders the image with the robot's reference point at configuration q (P̂ = q + p̂).
  void render(const Vec2& q, LineImage& image) const;
  /// Without the marker (the robot outside the picture).
  void renderScene(LineImage& image) const;
  const Camera2D& camera() const { return camera_; }
  double markerRadius() const { return radius_; }

 private:
  void renderImpl(const Vec2* marker, LineImage& image) const;
  Camera2D camera_;
  Vec2 p_hat_;
  double radius_;
  int supersample_;
  RayShooter shooter_;
  std::vector<Segment> edges_;
  Vec2 light_;
};

}  // namespace viscon
