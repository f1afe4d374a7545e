// Synthetic RGB images with exact area coverage (16×16 samples per pixel): the oracle of the
// vision tests.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "viscon/vision/image_view.h"

namespace viscon::vision_test {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Image(int w, int h, std::array<std::uint8_t, 3> background)
      : width(w), height(h), rgb(3u * w * h) {
    for (std::size_t i = 0; i < rgb.size(); i += 3)
      for (int c = 0; c < 3; ++c)
        rgb[i + static_cast<std::size_t>(c)] = background[static_cast<std::size_t>(c)];
  }
  vision::ImageView view() const { return {width, height, rgb.data()}; }
  /// Paints `colour` over the region `inside(u, v)` (continuous image coordinates, pixel
  /// centres at integers), blending each pixel by the fraction of its 16×16 samples inside.
  void paint(const std::function<bool(double, double)>& inside, std::array<double, 3> colour) {
    constexpr int n = 16;
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u) {
        int hits = 0;
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j)
            hits += inside(u - 0.5 + (i + 0.5) / n, v - 0.5 + (j + 0.5) / n) ? 1 : 0;
        if (hits == 0) continue;
        const double a = static_cast<double>(hits) / (n * n);
        std::uint8_t* p = rgb.data() + 3 * (static_cast<std::size_t>(v) * width + u);
        for (int c = 0; c < 3; ++c)
          p[c] = static_cast<std::uint8_t>(
              std::lround((1 - a) * p[c] + a * colour[static_cast<std::size_t>(c)]));
      }
  }
};

}  // namespace viscon::vision_test
