// VisualSurface sensing-resolution band (DESIGN §3).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "surface_test_util.h"
#include "viscon/common/error.h"
#include "viscon/surfaces/visual_surface.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;
using namespace surfaces_test;

// World direction parallel to the image plane and perpendicular (in the image) to the
// image of the segment.
Vec3 acrossImage(const Camera& camera, const SegmentFeature& seg) {
  const Vec2 d = (imageXY(camera, seg.end()) - imageXY(camera, seg.start())).normalized();
  const Vec2 perp = rotateCcw90(d);
  return perp.x() * camera.axisI() + perp.y() * camera.axisJ();
}

TEST(VisualSurfaceBand, HalfWidthMatchesClosedFormAndMembershipEdge) {
  std::mt19937_64 rng(41);
  for (int trial = 0; trial < 20; ++trial) {
    const Camera camera = randomCamera(rng);
    const SegmentFeature seg = randomSegment(rng);
    const VisualSurface s(camera, seg);
    const double visual_px = uniform(rng, 0.5, 3.0);
    const Vec3 m = acrossImage(camera, seg);
    for (int i = 0; i < 5; ++i) {
      const Vec3 p = s.point(uniform(rng, 0.2, 0.8), uniform(rng, 0.1, 0.9));
      const double depth = camera.depth(p);
      const double expected =
          visual_px * camera.sensor().pixel_width * depth / camera.focalLength();
      ASSERT_TRUE(s.bandHalfWidth(p, visual_px).has_value());
      EXPECT_NEAR(*s.bandHalfWidth(p, visual_px), expected, 1e-15);
      for (double side : {1.0, -1.0}) {
        // Where membership switches along the image-parallel direction.
        double lo = 0, hi = 10 * expected;
        ASSERT_TRUE(s.inBand(p, visual_px));
        ASSERT_FALSE(s.inBand(p + side * hi * m, visual_px));
        for (int k = 0; k < 100; ++k) {
          const double mid = 0.5 * (lo + hi);
          (s.inBand(p + side * mid * m, visual_px) ? lo : hi) = mid;
        }
        EXPECT_NEAR(lo, expected, 1e-9 * expected);
      }
    }
  }
}

// Independent image distance to the image curve: dense samples of X'(tau) from
// Camera::project, then a dense resampling around the best one.
double sampledImageDistance(const Camera& camera, const FeatureCurve& f, const Vec2& p) {
  auto dist = [&](double tau) { return (imageXY(camera, f.point(tau)) - p).norm(); };
  const int n = 20000;
  const double step = (f.tauMax() - f.tauMin()) / n;
  double best = 1e300, best_tau = f.tauMin();
  for (int i = 0; i <= n; ++i) {
    const double tau = f.tauMin() + step * i;
    if (dist(tau) < best) {
      best = dist(tau);
      best_tau = tau;
    }
  }
  const double lo = std::max(f.tauMin(), best_tau - step);
  const double hi = std::min(f.tauMax(), best_tau + step);
  for (int i = 0; i <= n; ++i) best = std::min(best, dist(lo + (hi - lo) * i / n));
  return best;
}

TEST(VisualSurfaceBand, MembershipMatchesPixelDistanceOnRandomPoints) {
  std::mt19937_64 rng(42);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Camera camera = randomCamera(rng);
    const double visual_px = 2.0;
    const double eps = visual_px * camera.sensor().pixel_width;
    for (const VisualSurface& s :
         {VisualSurface(camera, randomSegment(rng)), VisualSurface(camera, randomArc(rng))}) {
      for (int i = 0; i < 40; ++i) {
        // Points near the surface, displaced parallel to the image plane (depth stays
        // well inside the generating line's range).
        const Vec3 base = s.point(uniform(rng, s.tauMin(), s.tauMax()), uniform(rng, 0.1, 0.9));
        const double hw = *s.bandHalfWidth(base, visual_px);
        const Vec3 q = base + uniform(rng, -3, 3) * hw * camera.axisI() +
                       uniform(rng, -3, 3) * hw * camera.axisJ();
        const double d = sampledImageDistance(camera, s.feature(), imageXY(camera, q));
        if (std::abs(d - eps) < 1e-3 * eps) continue;  // too close to call
        EXPECT_EQ(s.inBand(q, visual_px), d <= eps) << d / eps;
        (d <= eps ? inside : outside)++;
        EXPECT_NEAR(s.imageDistance(imageXY(camera, q)).distance, d, 1e-4 * eps);
      }
    }
  }
  EXPECT_GT(inside, 20);
  EXPECT_GT(outside, 20);
}

TEST(VisualSurfaceBand, ClippedToTheLambdaRangeAlongTheRay) {
  std::mt19937_64 rng(43);
  const Camera camera = randomCamera(rng);
  const VisualSurface s(camera, randomSegment(rng), {0.2, 0.6, "f"});
  const double tau = 0.5;
  EXPECT_TRUE(s.inBand(s.point(tau, 0.25), 1.0));
  EXPECT_TRUE(s.inBand(s.point(tau, 0.55), 1.0));
  EXPECT_FALSE(s.inBand(s.point(tau, 0.1), 1.0));
  EXPECT_FALSE(s.inBand(s.point(tau, 0.7), 1.0));
  EXPECT_FALSE(s.inBand(camera.centre() + camera.axisK(), 1.0));
  EXPECT_FALSE(s.bandHalfWidth(camera.centre() + camera.axisK(), 1.0).has_value());
  try {
    s.inBand(s.point(tau, 0.3), -1.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("visual_px"));
  }
}

}  // namespace
}  // namespace viscon
