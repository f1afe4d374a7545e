// Extraction of a straight feature edge near its predicted image line (DESIGN §5).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "viscon/vision/image_view.h"

namespace viscon::vision {

/// Options of extractEdge.
struct EdgeOptions {
  double search_px = 25;           ///< half-width of the band searched around the prediction (> 0)
  double sample_step_px = 2;       ///< spacing of the search profiles along the prediction (> 0)
  double end_margin_px = 6;        ///< profiles this close to the predicted end points are skipped
  double min_gradient = 12;        ///< weaker grey-level steps (per pixel) are not edges (> 0)
  double inlier_px = 1.0;          ///< after the robust fit, points farther than this are dropped
  int min_points = 12;             ///< fewer edge points: not found (>= 2)
  std::vector<ImageDisc> exclude;  ///< regions to ignore (e.g. the marker, occluders)

  bool isValid(std::string* why = nullptr) const;
};

enum class EdgeStatus {
  kFound,
  kOutOfView,    ///< the predicted segment does not cross the image
  kTooFewPoints  ///< too few edge points in the band (occluded, no contrast, wrong prediction)
};

std::string_view toString(EdgeStatus status);

struct EdgeResult {
  EdgeStatus status = EdgeStatus::kTooFewPoints;
  Vec2 from = Vec2::Zero();  ///< the predicted end points projected onto the fitted line, px
  Vec2 to = Vec2::Zero();
  Vec2 point = Vec2::Zero();       ///< a point of the fitted line, px
  Vec2 direction = Vec2::UnitX();  ///< its unit direction (from → to)
  double rms_px = 0;               ///< RMS distance of the inlier points to the line
  int points = 0;                  ///< inlier edge points used
  std::vector<Vec2> samples;       ///< the inlier edge points, px (for overlays)
  bool ok() const { return status == EdgeStatus::kFound; }
  /// Signed distance of `uv` from the fitted line, pixels (positive to the left of from → to).
  double distance(const Vec2& uv) const;
};

/// Finds the image of a straight edge near the predicted segment predicted_from →
/// predicted_to (pixels). Along the prediction, every sample_step_px, the grey-level
/// gradient is read along the prediction's normal over ±search_px (bilinear, Sobel); the
/// strongest step of the dominant sign is located to sub-pixel precision by a parabola
/// through the three samples around it. A Huber line fit of those points, refitted by least
/// squares after dropping points farther than inlier_px, is the edge. Throws InputError on
/// an invalid image or options.
EdgeResult extractEdge(const ImageView& image, const Vec2& predicted_from, const Vec2& predicted_to,
                       const EdgeOptions& options = {});

}  // namespace viscon::vision
