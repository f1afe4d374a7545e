// Colours of the pictures: straight (not premultiplied) sRGB with alpha.
#pragma once

#include <cstdint>

namespace viscon {

/// An sRGB colour with opacity; every channel in [0, 1]. Straight alpha: r, g, b are the
/// colour itself, `a` how much of it covers what lies below (a = 1: opaque).
struct Color {
  double r = 0, g = 0, b = 0, a = 1;

  /// From 0xRRGGBB (opaque), e.g. Color::hex(0x264653).
  static constexpr Color hex(std::uint32_t rgb, double alpha = 1.0) {
    return {((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0, alpha};
  }
  /// The same colour with opacity `alpha`.
  constexpr Color withAlpha(double alpha) const { return {r, g, b, alpha}; }
  /// This colour composited over the opaque colour `below` (source-over), opaque result.
  constexpr Color over(const Color& below) const {
    return {a * r + (1 - a) * below.r, a * g + (1 - a) * below.g, a * b + (1 - a) * below.b, 1.0};
  }
};

}  // namespace viscon
