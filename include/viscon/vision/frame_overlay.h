// Rendered frames written as PNG with what the vision pipeline extracted drawn over them.
#pragma once

#include <string>
#include <vector>

#include "viscon/vision/image_view.h"

namespace viscon::vision {

/// What to draw over a frame (pixels).
struct Overlay {
  std::vector<Vec2> markers;  ///< extracted mark centroids: a cross and a circle each
  std::vector<Vec2> targets;  ///< desired images (e.g. Ĝ', X'(τ₁)): a square each
  struct Line {
    Vec2 from, to;
  };
  std::vector<Line> lines;   ///< extracted edges
  std::vector<Vec2> points;  ///< edge points: one dot each
  std::string caption;       ///< one line of text, top left
};

/// Writes `image` with `overlay` drawn on it as a PNG file at `path`. Throws InputError
/// naming the path when it cannot be written.
void writeOverlayPng(const std::string& path, const ImageView& image, const Overlay& overlay);

}  // namespace viscon::vision
