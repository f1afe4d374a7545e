// A borrowed RGB image, the input of the vision pipeline (DESIGN §5).
#pragma once

#include <cstdint>

#include "viscon/common/types.h"

namespace viscon::vision {

/// An RGB image owned elsewhere: `height` rows of `width` pixels, 3 bytes (R, G, B) per
/// pixel, row-major, the top row first. Pixel (u, v) is column u, row v, and its centre has
/// image coordinates (u, v): the convention of viscon::Sensor and OpenCV.
struct ImageView {
  int width = 0;
  int height = 0;
  const std::uint8_t* rgb = nullptr;

  /// Throws InputError naming `what` unless the size is positive and the data non-null.
  void validate(const char* what) const;
};

/// A disc in the image (pixels), e.g. a region that the edge search must ignore.
struct ImageDisc {
  Vec2 centre = Vec2::Zero();
  double radius = 0;
};

}  // namespace viscon::vision
