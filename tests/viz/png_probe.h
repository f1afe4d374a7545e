// Test helper: reads a PNG file back and samples its pixels (Cairo's PNG decoder).
#pragma once

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "viscon/viz/color.h"

namespace viscon::test {

/// A decoded PNG; pixel(x, y) gives 0..255 channels, un-premultiplied.
class PngProbe {
 public:
  explicit PngProbe(const std::string& path)
      : surface_(cairo_image_surface_create_from_png(path.c_str())) {
    if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cannot read PNG " + path);
  }
  ~PngProbe() { cairo_surface_destroy(surface_); }
  PngProbe(const PngProbe&) = delete;
  PngProbe& operator=(const PngProbe&) = delete;

  int width() const { return cairo_image_surface_get_width(surface_); }
  int height() const { return cairo_image_surface_get_height(surface_); }

  struct Rgba {
    int r, g, b, a;
  };
  Rgba pixel(int x, int y) const {
    const unsigned char* row =
        cairo_image_surface_get_data(surface_) + y * cairo_image_surface_get_stride(surface_);
    std::uint32_t v;
    std::memcpy(&v, row + 4 * x, 4);
    const int a = int(v >> 24);
    auto un = [a](std::uint32_t c) { return a == 0 ? 0 : int((c * 255 + a / 2) / a); };
    return {un((v >> 16) & 0xff), un((v >> 8) & 0xff), un(v & 0xff), a};
  }

 private:
  cairo_surface_t* surface_;
};

/// Largest channel difference between a pixel and an opaque colour, 0..255 levels.
inline int colourDistance(const PngProbe::Rgba& p, const Color& c) {
  auto d = [](int v, double ref) { return std::abs(v - int(std::lround(255 * ref))); };
  return std::max({d(p.r, c.r), d(p.g, c.g), d(p.b, c.b)});
}

}  // namespace viscon::test
