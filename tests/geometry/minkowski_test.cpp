#include "viscon/geometry/minkowski.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "geometry/random_polygons.h"
#include "viscon/common/check.h"

namespace viscon {
namespace {

// Convex hull by Andrew's monotone chain (counter-clockwise, no collinear points): the
// brute-force oracle for the sum of two convex polygons.
std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  const auto turn = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return cross2(a - o, b - o);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// A random convex polygon: the hull of random points in a disc.
Polygon randomConvex(std::mt19937& rng, const Vec2& c, double r, int n) {
  std::uniform_real_distribution<double> u(-r, r);
  std::vector<Vec2> pts;
  while (static_cast<int>(pts.size()) < n) {
    const Vec2 q(u(rng), u(rng));
    if (q.norm() < r) pts.push_back(c + q);
  }
  return Polygon(convexHull(pts));
}

TEST(Minkowski, ConvexSumEqualsHullOfVertexSums) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 20; ++trial) {
    const Polygon a = randomConvex(rng, {1, 0}, 1.0, 6 + trial);
    const Polygon b = randomConvex(rng, {-0.5, 2}, 0.7, 4 + trial % 5);
    std::vector<Vec2> sums;
    for (const Vec2& p : a.vertices())
      for (const Vec2& q : b.vertices()) sums.push_back(p + q);
    const Polygon hull(convexHull(sums));
    const PolygonSet sum = minkowskiSum(a, b);
    ASSERT_EQ(sum.size(), 1u);
    EXPECT_NEAR(sum.area(), hull.area(), 1e-12 * hull.area());
    EXPECT_TRUE(sum.polygons()[0].holes().empty());
    std::uniform_real_distribution<double> ux(-1.5, 3.0), uy(0.0, 4.5);
    for (int k = 0; k < 300; ++k) {
      const Vec2 q(ux(rng), uy(rng));
      if (test::distanceToBoundary(hull.vertices(), q) < 1e-9) continue;
      EXPECT_EQ(sum.contains(q), hull.contains(q));
    }
  }
}

// q ∈ O ⊕ (−R) iff the robot R translated by q meets O: checked by exact polygon
// intersection at sampled q, for non-convex obstacles and robots.
TEST(Minkowski, NonConvexCObstacleMatchesTranslatedRobotIntersection) {
  std::mt19937 rng(33);
  for (int trial = 0; trial < 8; ++trial) {
    const Polygon obstacle(test::randomStar(rng, {0, 0}, 7 + trial, 0.3, 1.2));
    const Polygon robot(test::randomStar(rng, {0.2, -0.1}, 5 + trial % 4, 0.1, 0.6));
    const PolygonSet co = cObstacle(obstacle, robot);
    std::uniform_real_distribution<double> u(-2.2, 2.2);
    int inside = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec2 q(u(rng), u(rng));
      const bool expected = intersects(robot.translated(q), obstacle);
      EXPECT_EQ(co.contains(q), expected) << "trial " << trial << " q " << format(q);
      inside += expected;
    }
    EXPECT_GT(inside, 20);
    EXPECT_LT(inside, 380);
  }
}

TEST(Minkowski, SumOfNonConvexPolygonsKeepsHoles) {
  // A U: the slot [1, 2] x [1, 3] shrinks by the cap's half-width 0.2 on three sides.
  const Polygon u({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  const Polygon cap = Polygon::rectangle(Box({-0.2, -0.2}, {0.2, 0.2}));
  EXPECT_NEAR(minkowskiSum(u, cap).area(), 3.4 * 3.4 - 0.6 * 2.0, 1e-12);
  // A cavity [1, 3]^2 reached through a slit 0.2 wide: the cap closes the slit, so the sum
  // has one hole, the cavity shrunk to [1.2, 2.8]^2.
  const Polygon c({{0, 0},
                   {4, 0},
                   {4, 4},
                   {2.1, 4},
                   {2.1, 3},
                   {3, 3},
                   {3, 1},
                   {1, 1},
                   {1, 3},
                   {1.9, 3},
                   {1.9, 4},
                   {0, 4}});
  const PolygonSet sum = minkowskiSum(c, cap);
  const auto pieces = sum.polygons();
  ASSERT_EQ(pieces.size(), 1u);
  ASSERT_EQ(pieces[0].holes().size(), 1u);
  EXPECT_NEAR(pieces[0].holes()[0].area(), 1.6 * 1.6, 1e-12);
  EXPECT_NEAR(sum.area(), 4.4 * 4.4 - 1.6 * 1.6, 1e-12);
  EXPECT_EQ(sum.locate({2, 2}), Containment::kOutside);
}

TEST(Minkowski, PointRobotGivesTheObstacles) {
  std::mt19937 rng(5);
  std::vector<Polygon> obstacles;
  for (int i = 0; i < 5; ++i)
    obstacles.emplace_back(test::randomStar(rng, {3.0 * i, 0.0}, 6, 0.5, 1.2));
  const PolygonSet all = cObstacleUnion(obstacles, std::nullopt);
  double total = 0.0;
  for (const Polygon& o : obstacles) {
    total += o.area();
    EXPECT_TRUE(PolygonSet(o).difference(cObstacle(o, std::nullopt)).empty());
  }
  EXPECT_NEAR(all.area(), total, 1e-12);
  EXPECT_EQ(all.size(), 5u);
}

TEST(Minkowski, UnionOfCObstaclesMatchesSampling) {
  std::mt19937 rng(8);
  std::vector<Polygon> obstacles;
  for (int i = 0; i < 6; ++i)
    obstacles.emplace_back(test::randomStar(rng, {1.1 * (i % 3), 1.1 * (i / 3)}, 6, 0.2, 0.5));
  const Polygon robot({{-0.2, -0.1}, {0.3, -0.1}, {0.0, 0.3}});
  const PolygonSet all = cObstacleUnion(obstacles, robot);
  std::vector<PolygonSet> single;
  for (const Polygon& o : obstacles) single.push_back(cObstacle(o, robot));
  std::uniform_real_distribution<double> ux(-1.0, 3.5), uy(-1.0, 2.5);
  for (int k = 0; k < 1000; ++k) {
    const Vec2 q(ux(rng), uy(rng));
    bool any = false;
    for (const PolygonSet& s : single) any |= s.contains(q);
    EXPECT_EQ(all.contains(q), any);
  }
  // A square robot of side s and square obstacle of side w: a square of side s + w.
  const Polygon box = Polygon::rectangle(Box({0, 0}, {2, 1}));
  const Polygon sq = Polygon::rectangle(Box({-0.5, 0}, {0.5, 1}));
  const PolygonSet co = cObstacle(box, sq);
  EXPECT_DOUBLE_EQ(co.area(), 3.0 * 2.0);
  EXPECT_EQ(co.boundingBox().lo(), Vec2(-0.5, -1));
  EXPECT_EQ(co.boundingBox().hi(), Vec2(2.5, 1));
}

// Components (and holes) too small for the disc: erosion removes them and dilation fills
// them, with several at once (the summand's small holes are dropped before the sum; the
// Minkowski sum's own filter of them crashed on two or more).
TEST(Minkowski, ErosionAndDilationWithManySmallPieces) {
  const Polygon big({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}});
  std::vector<Polygon> pieces{big};
  for (int i = 0; i < 4; ++i) {
    const double x = 1.2 + 0.1 * i;
    pieces.push_back(Polygon({{x, 0.2}, {x + 0.02, 0.2}, {x + 0.02, 0.22}, {x, 0.22}}));
  }
  const PolygonSet scattered = PolygonSet::unionOf(pieces);
  const double r = 0.05;
  const PolygonSet eroded = scattered.eroded(r);
  const PolygonSet alone = PolygonSet(big).eroded(r);
  EXPECT_GT(alone.area(), 0.7);
  EXPECT_LE(eroded.difference(alone).area() + alone.difference(eroded).area(), 1e-12);
  // A square with four small holes: its dilation has none.
  PolygonSet holed(big);
  for (int i = 0; i < 4; ++i) {
    const double x = 0.15 + 0.2 * i;
    holed = holed.difference(PolygonSet(Polygon({{x, 0.5}, {x + 0.02, 0.5}, {x + 0.02, 0.52}, {x, 0.52}})));
  }
  ASSERT_EQ(holed.polygons().front().holes().size(), 4u);
  const PolygonSet grown = holed.dilated(r), solid = PolygonSet(big).dilated(r);
  EXPECT_LE(grown.difference(solid).area() + solid.difference(grown).area(), 1e-12);
}

// A dumbbell whose neck is narrower than 2r erodes into two pieces. A simple polygon takes
// eroded()'s one-sum way (the holes of its complement's sum); with a far square beside it the
// general way (complement, sum, difference): the same set, and by the distance oracle.
TEST(Minkowski, ErosionOfASimplePolygonIntoTwoPiecesAgreesWithTheGeneralWay) {
  const std::vector<Vec2> ring{{0, 0}, {1, 0}, {1, 0.45}, {2, 0.45}, {2, 0}, {3, 0},
                               {3, 1}, {2, 1}, {2, 0.55}, {1, 0.55}, {1, 1}, {0, 1}};
  const Polygon dumbbell(ring);
  const double r = 0.1;
  const PolygonSet simple = PolygonSet(dumbbell).eroded(r);
  ASSERT_EQ(simple.size(), 2u);
  const Polygon far({{10, 10}, {11, 10}, {11, 11}, {10, 11}});
  const PolygonSet general = PolygonSet::unionOf(std::vector<Polygon>{dumbbell, far}).eroded(r)
                                 .intersection(PolygonSet(Box(Vec2(-1, -1), Vec2(4, 2))));
  EXPECT_LE(simple.difference(general).area() + general.difference(simple).area(), 1e-12);
  const double big = r / std::cos(std::numbers::pi / 32);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 3.2);
  for (int k = 0; k < 4000; ++k) {
    const Vec2 q(u(rng), u(rng) / 3.0);
    const double dist = dumbbell.contains(q) ? test::distanceToBoundary(ring, q) : -1.0;
    if (dist < r) EXPECT_FALSE(simple.contains(q)) << format(q);
    if (dist > big * (1 + 1e-9)) EXPECT_TRUE(simple.contains(q)) << format(q);
  }
}

}  // namespace
}  // namespace viscon
