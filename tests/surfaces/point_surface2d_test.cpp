#include "viscon/surfaces/point_surface2d.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "surface_test_util.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;
using namespace surfaces_test;

Vec2 randomVec2(std::mt19937_64& rng, double half) {
  return Vec2(uniform(rng, -half, half), uniform(rng, -half, half));
}

// A camera 2 - 4 m from the origin looking roughly at it, and a feature point near it.
Camera2D randomCamera2D(std::mt19937_64& rng) {
  const double angle = uniform(rng, -3.1, 3.1);
  const Vec2 centre = uniform(rng, 2.0, 4.0) * Vec2(std::cos(angle), std::sin(angle));
  return testCamera2D(centre, randomVec2(rng, 0.2) - centre);
}

double xi(const Camera2D& camera, const Vec2& p) {
  return camera.project(p).image.xi;
}

TEST(PointSurface2D, EveryPointProjectsOntoTheFeatureImage) {
  std::mt19937_64 rng(51);
  for (int trial = 0; trial < 50; ++trial) {
    const Camera2D camera = randomCamera2D(rng);
    const Vec2 a = randomVec2(rng, 0.5);
    const PointSurface2D s(camera, a, {-1.0, 1.001, "A"});
    EXPECT_NEAR((s.point(0) - a).norm(), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(camera.toLocal(s.imagePoint()).y()), 0.0, 1e-14);  // on the line
    EXPECT_NEAR(s.imageCoordinate(), xi(camera, a), 1e-18);
    for (int i = 0; i < 20; ++i) {
      const double lambda = uniform(rng, -1.0, 1.001);
      EXPECT_NEAR(camera.toPixel(xi(camera, s.point(lambda))), camera.toPixel(xi(camera, a)), 1e-9);
    }
    const GeneratingLine2D g = s.generatingLine();
    EXPECT_NEAR(cross2(g.direction, camera.centre() - a), 0.0, 1e-14);
    EXPECT_GT(g.direction.dot(camera.centre() - a), 0.0);
    EXPECT_TRUE(g.start.isApprox(s.point(-1.0)));
    EXPECT_TRUE(g.end.isApprox(s.point(1.001)));
  }
}

TEST(PointSurface2D, NormalPointsToPositiveWitness) {
  std::mt19937_64 rng(52);
  for (int trial = 0; trial < 20; ++trial) {
    const Camera2D camera = randomCamera2D(rng);
    const PointSurface2D s(camera, randomVec2(rng, 0.5));
    const Vec2 n = s.normal();
    EXPECT_NEAR(n.norm(), 1.0, 1e-15);
    EXPECT_NEAR(n.dot(s.generatingLine().direction), 0.0, 1e-15);
    const Vec2 on = s.point(uniform(rng, 0, 1));
    EXPECT_NEAR(s.witness(on).value, 0.0, 1e-15);
    EXPECT_GT(s.witness(on + 1e-4 * n).value, 0.0);
    EXPECT_LT(s.witness(on - 1e-4 * n).value, 0.0);
    // The witness is the image-coordinate difference.
    const Vec2 q = randomVec2(rng, 0.5);
    EXPECT_NEAR(s.witness(q).value, xi(camera, q) - s.imageCoordinate(), 1e-18);
  }
}

TEST(PointSurface2D, WitnessSignChangesWhereTheLineCrossesTheProjectionRay) {
  std::mt19937_64 rng(53);
  int crossings = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Camera2D camera = randomCamera2D(rng);
    const Vec2 a = randomVec2(rng, 0.5);
    const PointSurface2D s(camera, a);
    const Vec2 p = randomVec2(rng, 0.8), e = randomVec2(rng, 1.5);
    // Oracle: intersect p + u e with the line through A and c (cross products only), and
    // keep it when it is in front of the centre.
    const Vec2 r = camera.centre() - a;
    const double u_star = cross2(a - p, r) / cross2(e, r);
    const bool crosses = u_star >= 0 && u_star <= 1 &&
                         (p + u_star * e - camera.centre()).dot(a - camera.centre()) > 0;
    std::vector<double> found;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
      double lo = double(i) / n, hi = double(i + 1) / n;
      if ((s.witness(p + lo * e).value > 0) == (s.witness(p + hi * e).value > 0)) continue;
      for (int k = 0; k < 100; ++k) {
        const double m = 0.5 * (lo + hi);
        ((s.witness(p + m * e).value > 0) == (s.witness(p + lo * e).value > 0) ? lo : hi) = m;
      }
      found.push_back(lo);
    }
    if (crosses) {
      ASSERT_EQ(found.size(), 1u);
      EXPECT_NEAR(found[0], u_star, 1e-12);
      const SideWitness2D w = s.witness(p + u_star * e);
      const double lambda =
          (p + u_star * e - a).dot(s.imagePoint() - a) / (s.imagePoint() - a).squaredNorm();
      EXPECT_NEAR(w.lambda, lambda, 1e-9);
      ++crossings;
    } else {
      EXPECT_TRUE(found.empty());
    }
  }
  EXPECT_GT(crossings, 5);
  const PointSurface2D s(randomCamera2D(rng), Vec2::Zero());
  const SideWitness2D behind = s.witness(s.camera().centre() + s.camera().axisK());
  EXPECT_FALSE(behind.ok());
  EXPECT_EQ(behind.value, 0.0);
}

TEST(PointSurface2D, NearestPointMatchesBruteForce) {
  std::mt19937_64 rng(54);
  for (int trial = 0; trial < 50; ++trial) {
    const PointSurface2D s(randomCamera2D(rng), randomVec2(rng, 0.5), {-0.4, 0.9, "A"});
    const Vec2 q = randomVec2(rng, 3.0);
    const SurfacePoint2D n = s.nearestPoint(q);
    double brute = 1e300;
    for (int i = 0; i <= 100000; ++i)
      brute = std::min(brute, (s.point(-0.4 + 1.3 * i / 100000) - q).norm());
    EXPECT_LE(n.distance, brute + 1e-12);
    EXPECT_NEAR(n.distance, brute, 1e-7);  // the grid's own error
    EXPECT_NEAR((s.point(n.lambda) - n.point).norm(), 0.0, 1e-12);
  }
}

TEST(PointSurface2D, SegmentAndRayIntersectionMatchWitnessSampling) {
  std::mt19937_64 rng(55);
  int hits = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const PointSurface2D s(randomCamera2D(rng), randomVec2(rng, 0.5));
    const Vec2 mid = s.point(uniform(rng, -0.2, 1.2));
    const Vec2 e = randomVec2(rng, 2.0);
    const Vec2 p = mid - uniform(rng, 0, 1) * e;
    std::optional<double> expected;
    const int n = 4000;
    for (int i = 0; i < n && !expected; ++i) {
      double lo = double(i) / n, hi = double(i + 1) / n;
      if ((s.witness(p + lo * e).value > 0) == (s.witness(p + hi * e).value > 0)) continue;
      for (int k = 0; k < 100; ++k) {
        const double m = 0.5 * (lo + hi);
        ((s.witness(p + m * e).value > 0) == (s.witness(p + lo * e).value > 0) ? lo : hi) = m;
      }
      if (s.witness(p + lo * e).in_lambda_range) expected = lo;
    }
    const std::optional<SurfaceHit2D> hit = s.intersectSegment(p, p + e);
    ASSERT_EQ(hit.has_value(), expected.has_value());
    if (!hit) continue;
    ++hits;
    EXPECT_NEAR(hit->u, *expected, 1e-10);
    EXPECT_NEAR((hit->point - s.point(hit->lambda)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((hit->point - (p + hit->u * e)).norm(), 0.0, 1e-12);
    const std::optional<SurfaceHit2D> ray = s.intersectRay(p, e);
    ASSERT_TRUE(ray.has_value());
    EXPECT_NEAR(ray->u, hit->u, 1e-12);
  }
  EXPECT_GT(hits, 20);
}

// Point-in-convex-polygon by cross products (counter-clockwise vertices).
bool insidePolygon(const std::vector<Vec2>& poly, const Vec2& q) {
  for (std::size_t i = 0; i < poly.size(); ++i)
    if (cross2(poly[(i + 1) % poly.size()] - poly[i], q - poly[i]) < 0) return false;
  return true;
}

TEST(PointSurface2D, BandPolygonMatchesPixelTest) {
  std::mt19937_64 rng(56);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Camera2D camera = randomCamera2D(rng);
    const PointSurface2D s(camera, randomVec2(rng, 0.5), {0.1, 0.8, "A"});
    const double visual_px = uniform(rng, 0.5, 4.0);
    const std::vector<Vec2> poly = s.bandPolygon(visual_px);
    ASSERT_EQ(poly.size(), 4u);
    double area = 0;
    for (std::size_t i = 0; i < 4; ++i) area += cross2(poly[i], poly[(i + 1) % 4]);
    EXPECT_GT(area, 0.0);  // counter-clockwise
    const double d0 = camera.depth(s.point(0.1)), d1 = camera.depth(s.point(0.8));
    for (int i = 0; i < 200; ++i) {
      const Vec2 base = s.point(uniform(rng, -0.1, 1.0));
      const double hw = *s.bandHalfWidth(base, visual_px);
      const Vec2 q = base + uniform(rng, -3, 3) * hw * s.normal();
      // The pixel test: within visual_px pixels of A's image, depth within the range.
      const double px =
          std::abs(camera.toPixel(xi(camera, q)) - camera.toPixel(s.imageCoordinate()));
      const double depth = camera.depth(q);
      const bool depth_ok = depth >= std::min(d0, d1) && depth <= std::max(d0, d1);
      if (std::abs(px - visual_px) < 1e-6 || std::abs(depth - d0) < 1e-9 ||
          std::abs(depth - d1) < 1e-9)
        continue;
      const bool expected = px <= visual_px && depth_ok;
      EXPECT_EQ(s.inBand(q, visual_px), expected);
      EXPECT_EQ(insidePolygon(poly, q), expected);
      (expected ? inside : outside)++;
    }
    // Band width at depth D parallel to the image line: 2 visual_px pixel_width D / d_f.
    const double eps = visual_px * camera.sensor().pixel_width;
    const double w = (camera.unprojectAtDepth(s.imageCoordinate() + eps, d0) -
                      camera.unprojectAtDepth(s.imageCoordinate() - eps, d0))
                         .norm();
    EXPECT_NEAR(w, 2 * *s.bandHalfWidth(s.point(0.1), visual_px), 1e-12);
  }
  EXPECT_GT(inside, 200);
  EXPECT_GT(outside, 200);
}

TEST(PointSurface2D, FieldOfView) {
  // Looking along -y from (0, 3): the view's half-width at depth 3 is 0.01 * 3 / 0.02 = 1.5.
  const Camera2D camera = testCamera2D(Vec2(0, 3), Vec2(0, -1));
  EXPECT_TRUE(PointSurface2D(camera, Vec2(1.0, 0)).inFieldOfView());
  EXPECT_FALSE(PointSurface2D(camera, Vec2(1.6, 0)).inFieldOfView());
  EXPECT_FALSE(PointSurface2D(camera, Vec2(-1.6, 0)).inFieldOfView());
  const PointSurface2D edge(camera, Vec2(1.49, 0));
  EXPECT_TRUE(edge.inFieldOfView());
  EXPECT_TRUE(edge.bandInFieldOfView(0.5));
  EXPECT_FALSE(edge.bandInFieldOfView(5.0));  // 3.4 px from the edge
}

TEST(PointSurface2D, ConfigurationSpaceIsTranslationByMinusPHat) {
  std::mt19937_64 rng(57);
  const PointSurface2D s(randomCamera2D(rng), randomVec2(rng, 0.5));
  const Vec2 p_hat(0.05, -0.12);
  const PointSurface2D cs = s.configurationSpace(p_hat);
  for (int i = 0; i < 20; ++i) {
    const double lambda = uniform(rng, 0, 1);
    EXPECT_NEAR((cs.point(lambda) + p_hat - s.point(lambda)).norm(), 0.0, 1e-15);
    const Vec2 q = cs.point(lambda) + randomVec2(rng, 0.01);
    EXPECT_NEAR(cs.witness(q).value, s.witness(q + p_hat).value, 1e-18);
    EXPECT_EQ(cs.inBand(q, 3.0), s.inBand(q + p_hat, 3.0));
    EXPECT_NEAR(cs.nearestPoint(q).distance, s.nearestPoint(q + p_hat).distance, 1e-15);
    // q on the C-space surface iff q + p_hat on S.
    EXPECT_NEAR(s.witness(cs.point(lambda) + p_hat).value, 0.0, 1e-15);
  }
  const std::vector<Vec2> band = cs.bandPolygon(1.0), world = s.bandPolygon(1.0);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR((band[i] + p_hat - world[i]).norm(), 0, 1e-15);
  const auto hc =
      cs.intersectSegment(cs.point(0.5) - Vec2(0.1, 0.1), cs.point(0.5) + Vec2(0.1, 0.1));
  ASSERT_TRUE(hc.has_value());
  EXPECT_NEAR(hc->lambda, 0.5, 1e-9);
}

TEST(PointSurface2D, BadInputIsInputError) {
  const Camera2D camera = testCamera2D(Vec2(0, 3), Vec2(0, -1));
  try {
    PointSurface2D(camera, Vec2(0, 5), {0, 1, "A"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'A'"));
    EXPECT_THAT(e.what(), HasSubstr("at or behind the centre of projection"));
  }
  EXPECT_THROW(PointSurface2D(camera, Vec2(0, 3)), InputError);
  try {
    PointSurface2D(camera, Vec2(0, 0), {0, 1.5, "A"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("reaches the centre of projection"));
  }
  EXPECT_THROW(PointSurface2D(camera, Vec2(0, 0), {0.5, 0.5, "A"}), InputError);
  const PointSurface2D s(camera, Vec2(0, 0));
  EXPECT_THROW(s.bandPolygon(-1.0), InputError);
  EXPECT_THROW(s.intersectRay(Vec2::Zero(), Vec2::Zero()), InputError);
}

}  // namespace
}  // namespace viscon
