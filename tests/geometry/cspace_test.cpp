#include "viscon/geometry/cspace.h"

#include <gtest/gtest.h>

#include <random>

#include "geometry/random_polygons.h"

namespace viscon {
namespace {

TEST(CSpace, SquareRobotAmongSquares) {
  const Box bounds({0, 0}, {10, 6});
  std::vector<Polygon> obstacles{Polygon::rectangle(Box({2, 2}, {4, 4})),
                                 Polygon::rectangle(Box({6, 1}, {7, 5}))};
  const Polygon robot = Polygon::rectangle(Box({0, 0}, {1, 1}));  // reference point at a corner
  const CSpace cs(bounds, obstacles, robot);
  // O ⊕ (−R) for R = [0,1]^2 is O grown by 1 to the left and below.
  EXPECT_DOUBLE_EQ(cs.cObstacles().area(), 3 * 3 + 2 * 5);
  EXPECT_DOUBLE_EQ(cs.free().area(), 60.0 - 19.0);
  EXPECT_TRUE(cs.isFree({0.5, 0.5}));
  EXPECT_FALSE(cs.isFree({1.5, 1.5}));  // robot [1.5, 2.5]^2 overlaps [2, 4]^2
  EXPECT_TRUE(cs.isFree({1, 1.5}));     // touching is free (closed free space)
  EXPECT_FALSE(cs.isFree({11, 1}));
  // Boundary edges: the first C-obstacle [1,4]^2 is a hole (4 edges); the second, [5,7]x[0,5],
  // reaches the bottom of the bounds and notches the outer ring (3 edges), which splits
  // the bottom side in two (5 bounds edges).
  ASSERT_EQ(cs.boundaryEdges().size(), 12u);
  int bounds_edges = 0;
  for (const BoundaryEdge& e : cs.boundaryEdges()) bounds_edges += e.kind == BoundaryEdge::kBounds;
  EXPECT_EQ(bounds_edges, 5);
  // The notch's left wall x = 5: with free space on the left it is walked
  // upward (from (5,0) to (5,5)) with normal (−1, 0), into free space.
  bool found = false;
  for (const BoundaryEdge& e : cs.boundaryEdges()) {
    if (e.a == Vec2(5, 0) && e.b == Vec2(5, 5)) {
      found = true;
      EXPECT_EQ(e.kind, BoundaryEdge::kObstacle);
      EXPECT_NEAR((e.normal - Vec2(-1, 0)).norm(), 0.0, 1e-15);
    }
  }
  EXPECT_TRUE(found);
}

// Normals point into free space, tangents are unit and free space lies to the left.
TEST(CSpace, BoundaryEdgeNormalsPointIntoFreeSpace) {
  std::mt19937 rng(12);
  std::vector<Polygon> obstacles;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      obstacles.emplace_back(test::randomStar(rng, {2.0 + 2.5 * i, 2.0 + 2.5 * j}, 7, 0.4, 0.9));
  const Polygon robot(test::randomStar(rng, {0, 0}, 5, 0.1, 0.3));
  const Box bounds({0, 0}, {11, 8});
  const CSpace cs(bounds, obstacles, robot);
  ASSERT_FALSE(cs.boundaryEdges().empty());
  for (const BoundaryEdge& e : cs.boundaryEdges()) {
    EXPECT_NEAR(e.tangent.norm(), 1.0, 1e-12);
    EXPECT_NEAR(e.normal.dot(e.tangent), 0.0, 1e-12);
    EXPECT_NEAR(cross2(e.tangent, e.normal), 1.0, 1e-12);
    if ((e.b - e.a).norm() < 1e-6) continue;
    const Vec2 mid = 0.5 * (e.a + e.b);
    const double h = 1e-7;
    EXPECT_TRUE(cs.isFree(mid + h * e.normal));
    EXPECT_FALSE(cs.isFree(mid - h * e.normal));
    if (e.kind == BoundaryEdge::kObstacle) {
      EXPECT_TRUE(cs.cObstacles().contains(mid - h * e.normal));
    }
  }
  // The free area is the box minus the clipped C-obstacles.
  EXPECT_NEAR(cs.free().area(),
              bounds.area() - cs.cObstacles().intersection(PolygonSet(bounds)).area(), 1e-9);
}

TEST(CSpace, RaysFromFreeSpaceHitTheNearestBoundaryEdge) {
  std::mt19937 rng(13);
  std::vector<Polygon> obstacles;
  for (int i = 0; i < 3; ++i)
    obstacles.emplace_back(test::randomStar(rng, {2.0 + 3.0 * i, 3.0}, 8, 0.5, 1.2));
  const CSpace cs(Box({0, 0}, {10, 6}), obstacles, std::nullopt);
  std::vector<Segment> segs;
  for (const BoundaryEdge& e : cs.boundaryEdges()) segs.push_back({e.a, e.b});
  std::uniform_real_distribution<double> ux(0, 10), uy(0, 6), ang(0, 2 * M_PI);
  int tested = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec2 q(ux(rng), uy(rng));
    if (!cs.isFree(q)) continue;
    ++tested;
    const double a = ang(rng);
    const Vec2 d(std::cos(a), std::sin(a));
    const auto hit = cs.shoot(q, d);
    ASSERT_TRUE(hit);  // the bounds close free space
    const auto brute = firstHit(segs, q, d);
    ASSERT_TRUE(brute);
    EXPECT_EQ(hit->segment, brute->segment);
    // The hit edge faces the ray: it arrives from free space, against the normal.
    EXPECT_LE(d.dot(cs.boundaryEdges()[hit->segment].normal), 1e-12);
    // Just before the hit the robot is still free.
    EXPECT_TRUE(cs.isFree(q + (hit->t * (1 - 1e-9)) * d));
  }
  EXPECT_GT(tested, 200);
}

}  // namespace
}  // namespace viscon
