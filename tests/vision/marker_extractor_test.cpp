// Marker extraction against discs of known sub-pixel centre drawn with exact area coverage.
#include "viscon/vision/marker_extractor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "viscon/common/error.h"
#include "vision/synthetic_image.h"

namespace viscon::vision {
namespace {

using vision_test::Image;

Image discImage(const Vec2& c, double r) {
  Image im(160, 120, {130, 118, 100});  // a brownish table
  im.paint([&](double u, double v) { return (Vec2(u, v) - c).norm() < r; }, {255, 0, 0});
  return im;
}

TEST(MarkerExtractor, SubPixelCentroidOfAnAntialiasedDisc) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(40, 120), y(30, 90), r(3.0, 8.0);
  double worst = 0;
  for (int i = 0; i < 20; ++i) {
    const Vec2 c(x(rng), y(rng));
    const double radius = r(rng);
    const Image im = discImage(c, radius);
    const MarkerResult m = extractMarker(im.view());
    ASSERT_TRUE(m.ok());
    worst = std::max(worst, (m.centroid - c).norm());
    EXPECT_NEAR(m.area, std::numbers::pi * radius * radius,
                0.03 * std::numbers::pi * radius * radius);
  }
  std::printf("worst centroid error %.4f px\n", worst);
  EXPECT_LT(worst, 0.03);
}

TEST(MarkerExtractor, ColourAndSearchWindowSelectTheMark) {
  Image im(160, 120, {90, 90, 90});
  const Vec2 red(40.3, 60.7), green(120.2, 30.6);
  im.paint([&](double u, double v) { return (Vec2(u, v) - red).norm() < 5; }, {255, 0, 0});
  im.paint([&](double u, double v) { return (Vec2(u, v) - green).norm() < 5; }, {0, 220, 0});
  MarkerOptions o;
  o.colour = MarkColour::kGreen;
  EXPECT_LT((extractMarker(im.view(), o).centroid - green).norm(), 0.03);
  // A window around the red mark, looking for green: nothing.
  o.predicted = red;
  o.search_radius_px = 20;
  EXPECT_EQ(extractMarker(im.view(), o).status, MarkerStatus::kNotFound);
  o.colour = MarkColour::kRed;
  EXPECT_LT((extractMarker(im.view(), o).centroid - red).norm(), 0.03);
}

TEST(MarkerExtractor, MissingAndCutOffMarksAreReported) {
  const Image empty(80, 60, {100, 100, 100});
  EXPECT_EQ(extractMarker(empty.view()).status, MarkerStatus::kNotFound);
  const Image cut = discImage(Vec2(2.0, 50.0), 6.0);  // half outside the image
  EXPECT_EQ(extractMarker(cut.view()).status, MarkerStatus::kAtImageBorder);
  MarkerOptions bad;
  bad.min_contrast = 0;
  EXPECT_THROW(extractMarker(empty.view(), bad), InputError);
  EXPECT_THROW(extractMarker(ImageView{}), InputError);
}

}  // namespace
}  // namespace viscon::vision
