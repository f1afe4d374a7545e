// Extraction of a coloured mark (P̂'s marker sphere, the goal mark) from an RGB image, with a
// sub-pixel centroid (DESIGN §5).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "viscon/vision/image_view.h"

namespace viscon::vision {

/// The colour channel that marks stand out in.
enum class MarkColour { kRed, kGreen, kBlue };

/// Options of extractMarker.
struct MarkerOptions {
  MarkColour colour = MarkColour::kRed;
  /// A pixel is part of a mark when its colour channel exceeds the larger of the other two
  /// by more than this (grey levels, 0..255, > 0).
  double min_contrast = 60;
  int min_pixels = 3;  ///< smaller blobs are not marks (> 0)
  /// Where to look: the disc of search_radius_px around `predicted` (pixels), or the whole
  /// image when `predicted` is empty or the radius is 0.
  std::optional<Vec2> predicted;
  double search_radius_px = 0;

  bool isValid(std::string* why = nullptr) const;
};

/// Why extraction gave no usable centroid.
enum class MarkerStatus {
  kFound,
  kNotFound,      ///< no blob of the colour (out of view, occluded, behind the camera)
  kAtImageBorder  ///< the blob touches the image border: cut off, its centroid is biased
};

std::string_view toString(MarkerStatus status);

struct MarkerResult {
  MarkerStatus status = MarkerStatus::kNotFound;
  Vec2 centroid = Vec2::Zero();  ///< (u, v), pixels
  double area = 0;               ///< the blob's area, pixels (sum of coverage weights)
  int pixels = 0;                ///< pixels above the contrast threshold
  bool ok() const { return status == MarkerStatus::kFound; }
};

/// The centroid of the largest blob of `options.colour`. Each pixel p of the blob and of a
/// 2-pixel rim around it gets the coverage weight
///   w(p) = clamp((D(p) − D_bg) / (D_fg − D_bg), 0, 1),  D = colour − max(other two),
/// with D_fg the median of D inside the blob and D_bg the median of D on a ring around
/// it, so an antialiased border pixel counts with the fraction of it the mark covers; the
/// centroid is Σ w p / Σ w. Throws InputError on an invalid image or options.
MarkerResult extractMarker(const ImageView& image, const MarkerOptions& options = {});

}  // namespace viscon::vision
