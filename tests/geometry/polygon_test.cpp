#include "viscon/geometry/polygon.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "geometry/random_polygons.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

std::string errorOf(std::vector<Vec2> v, std::string_view what = "obstacle 'table'") {
  try {
    Polygon p(std::move(v), what);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PolygonValidation, FewerThanThreeVertices) {
  EXPECT_THAT(errorOf({{0, 0}, {1, 0}}), HasSubstr("fewer than 3"));
  EXPECT_THAT(errorOf({{0, 0}, {1, 0}}), HasSubstr("obstacle 'table'"));
  EXPECT_THAT(errorOf({}), HasSubstr("fewer than 3"));
}

TEST(PolygonValidation, NonFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(errorOf({{0, 0}, {1, nan}, {0, 1}}), HasSubstr("vertex 1"));
  EXPECT_THAT(errorOf({{0, 0}, {1, 0}, {inf, 1}}), HasSubstr("not finite"));
}

TEST(PolygonValidation, RepeatedVertices) {
  // Consecutive repetition.
  EXPECT_THAT(errorOf({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), HasSubstr("vertex 1 and vertex 2"));
  // Non-consecutive: the boundary passes through (1, 1) twice (a pinched polygon).
  const std::string msg = errorOf({{0, 0}, {1, 1}, {2, 0}, {2, 2}, {1, 1}, {0, 2}});
  EXPECT_THAT(msg, HasSubstr("vertex 1 and vertex 4"));
  EXPECT_THAT(msg, HasSubstr("repeated vertex"));
}

TEST(PolygonValidation, ZeroArea) {
  EXPECT_THAT(errorOf({{0, 0}, {1, 1}, {2, 2}}), HasSubstr("zero area"));
  EXPECT_THAT(errorOf({{0, 0}, {2, 0}, {1, 0}, {3, 0}}), HasSubstr("zero area"));
}

TEST(PolygonValidation, SelfIntersectionNamesTheCrossingEdges) {
  // Bow-tie: edge 0 (0,0)->(1,1) crosses edge 2 (1,0)->(0,1).
  const std::string msg = errorOf({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  EXPECT_THAT(msg, HasSubstr("edge 0 (0, 0) -> (1, 1)"));
  EXPECT_THAT(msg, HasSubstr("edge 2 (1, 0) -> (0, 1)"));
  EXPECT_THAT(msg, HasSubstr("self-intersection"));
  // A vertex touching a non-adjacent edge is also a self-intersection.
  EXPECT_THAT(errorOf({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}), HasSubstr("self-intersection"));
  // Boundary doubling back along itself (a spike).
  EXPECT_THAT(errorOf({{0, 0}, {2, 0}, {1, 0}, {1, 1}}), HasSubstr("doubles back"));
}

TEST(PolygonValidation, ClockwiseIsRejectedAndAnyOrientationReverses) {
  const std::vector<Vec2> cw{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_THAT(errorOf(cw), HasSubstr("clockwise"));
  const Polygon p = Polygon::anyOrientation(cw);
  EXPECT_NEAR(p.area(), 1.0, 1e-15);
  EXPECT_GT(test::shoelace(p.vertices()), 0.0);
  EXPECT_THROW(Polygon::anyOrientation({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), InputError);
}

TEST(PolygonArea, ClosedForms) {
  EXPECT_DOUBLE_EQ(Polygon::rectangle(Box({-1, 2}, {3, 2.5})).area(), 2.0);
  EXPECT_DOUBLE_EQ(Polygon({{0, 0}, {4, 0}, {0, 3}}).area(), 6.0);
  for (int k : {3, 5, 8, 100}) {
    const double r = 1.7;
    const double exact = 0.5 * k * r * r * std::sin(2.0 * std::numbers::pi / k);
    EXPECT_NEAR(Polygon::regular({10, -3}, r, k, 0.3).area(), exact, 1e-12 * exact) << k;
  }
  // Far from the origin the area is still accurate (computed relative to vertex 0).
  EXPECT_NEAR(Polygon::rectangle(Box({1e8, 1e8}, {1e8 + 1, 1e8 + 2})).area(), 2.0, 1e-7);
}

TEST(PolygonArea, RandomPolygonsMatchShoelace) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const auto v = test::randomStar(rng, {1, 2}, 3 + trial % 20, 0.2, 2.0);
    EXPECT_NEAR(Polygon(v).area(), test::shoelace(v), 1e-12);
  }
}

TEST(PolygonContainment, MatchesWindingNumber) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int trial = 0; trial < 30; ++trial) {
    const auto v = test::randomStar(rng, {0, 0}, 4 + trial, 0.3, 2.0);
    const Polygon p(v);
    for (int s = 0; s < 300; ++s) {
      const Vec2 q(u(rng), u(rng));
      if (test::distanceToBoundary(v, q) < 1e-9) continue;  // oracle is inexact there
      const bool inside = test::windingNumber(v, q) != 0;
      EXPECT_EQ(p.locate(q), inside ? Containment::kInside : Containment::kOutside);
    }
    for (const Vec2& vertex : v) EXPECT_EQ(p.locate(vertex), Containment::kBoundary);
  }
}

TEST(PolygonContainment, BoundaryIsExact) {
  const Polygon p({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  EXPECT_EQ(p.locate({1.5, 0}), Containment::kBoundary);
  EXPECT_EQ(p.locate({3, 0.1}), Containment::kBoundary);
  EXPECT_EQ(p.locate({1.5, std::nextafter(0.0, 1.0)}), Containment::kInside);
  EXPECT_EQ(p.locate({1.5, -std::nextafter(0.0, 1.0)}), Containment::kOutside);
  // A point on a slanted edge: (0.1, 0.2) is exactly on the line through (0,0) and (0.5,1)
  // only if the decimal rounding agrees; use dyadic values that are exact.
  const Polygon t({{0, 0}, {1, 0}, {0.5, 1}});
  EXPECT_EQ(t.locate({0.25, 0.5}), Containment::kBoundary);
  EXPECT_EQ(t.locate({0.25, std::nextafter(0.5, 0.0)}), Containment::kInside);
  EXPECT_EQ(t.locate({0.25, std::nextafter(0.5, 1.0)}), Containment::kOutside);
}

TEST(Polygon, BoundingBoxConvexityReflection) {
  const Polygon l({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  EXPECT_EQ(l.boundingBox().lo(), Vec2(0, 0));
  EXPECT_EQ(l.boundingBox().hi(), Vec2(2, 3));
  EXPECT_FALSE(l.isConvex());
  EXPECT_TRUE(Polygon::regular({0, 0}, 1, 7).isConvex());
  const Polygon r = l.reflected();
  EXPECT_NEAR(r.area(), l.area(), 1e-15);
  EXPECT_EQ(r.locate({-0.5, -2.5}), Containment::kInside);
}

TEST(Polygon, IntersectsMatchesSampling) {
  const Polygon a({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  EXPECT_TRUE(intersects(a, Polygon({{1, 1}, {3, 1}, {3, 3}})));
  EXPECT_TRUE(intersects(a, Polygon({{2, 0}, {3, 0}, {3, 1}})));        // touching edge
  EXPECT_TRUE(intersects(a, Polygon({{0.5, 0.5}, {1, 0.5}, {1, 1}})));  // contained
  EXPECT_TRUE(intersects(Polygon({{0.5, 0.5}, {1, 0.5}, {1, 1}}), a));  // contains
  EXPECT_FALSE(intersects(a, Polygon({{2.5, 0}, {3, 0}, {3, 1}})));
}

}  // namespace
}  // namespace viscon
