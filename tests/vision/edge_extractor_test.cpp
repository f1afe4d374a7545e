// Edge extraction against straight grey-level steps of known position drawn with exact area
// coverage, from a prediction that is off by pixels and degrees.
#include "viscon/vision/edge_extractor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "viscon/common/error.h"
#include "vision/synthetic_image.h"

namespace viscon::vision {
namespace {

using vision_test::Image;

struct Step {
  Vec2 a, b;  // two points of the true edge line
  Image image{200, 150, {60, 70, 90}};
  Step(const Vec2& a_, const Vec2& b_) : a(a_), b(b_) {
    const Vec2 d = (b - a).normalized();
    image.paint([&](double u, double v) { return cross2(d, Vec2(u, v) - a) > 0; }, {170, 180, 200});
  }
};

TEST(EdgeExtractor, FindsTheStepToSubPixelFromAnOffPrediction) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ang(-0.6, 0.6), off(-12, 12), tilt(-0.035, 0.035);
  double worst = 0;
  for (int i = 0; i < 20; ++i) {
    const double t = ang(rng);
    const Vec2 mid(100.3, 74.6), d(std::cos(t), std::sin(t));
    const Step s(mid - 70 * d, mid + 70 * d);
    // The prediction: shifted across and turned by up to 2°.
    const double e = tilt(rng);
    const Vec2 dp(std::cos(t + e), std::sin(t + e));
    const Vec2 shift = off(rng) * rotateCcw90(d);
    const EdgeResult r = extractEdge(s.image.view(), mid + shift - 60 * dp, mid + shift + 60 * dp);
    ASSERT_TRUE(r.ok()) << i;
    worst = std::max({worst, std::abs(r.distance(s.a)), std::abs(r.distance(s.b))});
  }
  std::printf("worst edge distance %.4f px\n", worst);
  EXPECT_LT(worst, 0.15);
}

TEST(EdgeExtractor, IgnoresAnExcludedOccluder) {
  const Step s(Vec2(20.2, 40.1), Vec2(180.7, 100.4));
  Image im = s.image;
  const Vec2 c = 0.5 * (s.a + s.b);
  im.paint([&](double u, double v) { return (Vec2(u, v) - c).norm() < 9; }, {255, 0, 0});
  EdgeOptions o;
  o.exclude.push_back({c, 14});
  const EdgeResult r = extractEdge(im.view(), s.a + Vec2(2, 5), s.b + Vec2(-3, 6), o);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(std::abs(r.distance(s.a)), 0.15);
  EXPECT_LT(std::abs(r.distance(s.b)), 0.15);
  for (const Vec2& p : r.samples) EXPECT_GT((p - c).norm(), 14 - 1e-9);
}

TEST(EdgeExtractor, ReportsOutOfViewAndMissingEdges) {
  const Step s(Vec2(20, 40), Vec2(180, 100));
  EXPECT_EQ(extractEdge(s.image.view(), Vec2(400, 400), Vec2(500, 450)).status,
            EdgeStatus::kOutOfView);
  const Image flat(200, 150, {80, 80, 80});
  EXPECT_EQ(extractEdge(flat.view(), Vec2(20, 40), Vec2(180, 100)).status,
            EdgeStatus::kTooFewPoints);
  EdgeOptions bad;
  bad.search_px = -1;
  EXPECT_THROW(extractEdge(s.image.view(), Vec2(20, 40), Vec2(180, 100), bad), InputError);
  EXPECT_THROW(extractEdge(s.image.view(), Vec2(NAN, 40), Vec2(180, 100)), InputError);
}

}  // namespace
}  // namespace viscon::vision
