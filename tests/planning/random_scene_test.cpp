#include "viscon/planning/random_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "viscon/common/error.h"
#include "viscon/geometry/polygon_set.h"

namespace viscon {
namespace {

// Distance from p to the closed segment [a, b] (independent of the generator's own test).
double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double s = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (a + s * e - p).norm();
}

std::size_t totalEdges(const RandomScene& s) {
  std::size_t n = 0;
  for (const Polygon& p : s.obstacles) n += p.size();
  return n;
}

// Checks that the goal is one segment on a free-space boundary edge of the C-space that
// faces v: found by a search of its own, confirmed by exact point location.
void expectGoalOnFacingBoundaryEdge(const RandomScene& s, const Vec2& v, double min_facing) {
  ASSERT_EQ(s.goal.segments.size(), 1u);
  const Segment& g = s.goal.segments[0];
  ASSERT_GT((g.b - g.a).norm(), 0.0);
  const auto& edges = s.cspace.boundaryEdges();
  int holders = 0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const BoundaryEdge& e = edges[i];
    if (distanceToSegment(g.a, e.a, e.b) > 1e-9 || distanceToSegment(g.b, e.a, e.b) > 1e-9)
      continue;
    ++holders;
    EXPECT_EQ(i, s.goal_edge);
    EXPECT_EQ(e.kind, BoundaryEdge::kObstacle);
    EXPECT_LT(e.normal.dot(v.normalized()), -min_facing);
    // Same direction as the edge: free space on the goal's left too.
    EXPECT_GT((g.b - g.a).normalized().dot(e.tangent), 1.0 - 1e-12);
  }
  EXPECT_EQ(holders, 1);
  // Exact: the whole goal is in the closed free space, on its boundary.
  EXPECT_EQ(s.cspace.free().classifySegment(g.a, g.b), SegmentPlacement::kInside);
  const Vec2 mid = 0.5 * (g.a + g.b);
  EXPECT_EQ(s.cspace.free().locate(mid), Containment::kBoundary);
  const Vec2 n = edges[s.goal_edge].normal;
  EXPECT_TRUE(s.cspace.isFree(mid + 1e-6 * n));
  EXPECT_FALSE(s.cspace.isFree(mid - 1e-6 * n));
}

TEST(RandomScene, DisjointScenesAreValid) {
  for (const std::size_t n : {3u, 17u, 100u, 1000u}) {
    const RandomScene s = generateScene(n, 7);
    SCOPED_TRACE("n = " + std::to_string(n));
    EXPECT_EQ(s.edges, n);
    EXPECT_EQ(totalEdges(s), n);  // exactly n, so well within ±10%
    int convex = 0, nonconvex = 0;
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      const Polygon& p = s.obstacles[i];
      EXPECT_GE(p.size(), 3u);
      EXPECT_LE(p.size(), 8u);
      // Re-validate from the raw vertices (simple, CCW, non-zero area); throws if not.
      EXPECT_NO_THROW(Polygon(p.vertices(), "re-validated obstacle"));
      EXPECT_GT(Polygon::signedArea(p.vertices()), 0.0);
      (p.isConvex() ? convex : nonconvex)++;
      const Box bb = p.boundingBox();
      EXPECT_GT(bb.lo().x(), s.bounds.lo().x());
      EXPECT_GT(bb.lo().y(), s.bounds.lo().y());
      EXPECT_LT(bb.hi().x(), s.bounds.hi().x());
      EXPECT_LT(bb.hi().y(), s.bounds.hi().y());
      for (std::size_t j = i + 1; j < s.obstacles.size(); ++j)
        if (bb.expanded(0.05).overlaps(s.obstacles[j].boundingBox())) {
          EXPECT_FALSE(intersects(p, s.obstacles[j])) << "obstacles " << i << ", " << j;
        }
    }
    if (n >= 100) {
      EXPECT_GT(convex, 0);
      EXPECT_GT(nonconvex, 0);
    }
    // Disjoint obstacles inside the bounds: the free space has the bounds as outer ring and
    // one hole per obstacle, so its boundary has exactly n obstacle edges and 4 bounds edges.
    std::size_t obstacle_edges = 0, bounds_edges = 0;
    for (const BoundaryEdge& e : s.cspace.boundaryEdges())
      (e.kind == BoundaryEdge::kObstacle ? obstacle_edges : bounds_edges)++;
    EXPECT_EQ(obstacle_edges, n);
    EXPECT_EQ(bounds_edges, 4u);
    expectGoalOnFacingBoundaryEdge(s, RandomSceneOptions{}.velocity, 0.0);
  }
}

TEST(RandomScene, OverlappingScenesAreValid) {
  RandomSceneOptions o;
  o.overlapping = true;
  o.occupancy = 1.0;
  o.max_radius = 0.45;
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const RandomScene s = generateScene(300, seed, o);
    SCOPED_TRACE("seed = " + std::to_string(seed));
    EXPECT_EQ(totalEdges(s), 300u);
    for (const Polygon& p : s.obstacles) EXPECT_NO_THROW(Polygon(p.vertices()));
    expectGoalOnFacingBoundaryEdge(s, o.velocity, 0.0);
  }
  // Dense placement does make some obstacles overlap (that is the point of the option).
  const RandomScene s = generateScene(300, 1, o);
  int overlaps = 0;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    for (std::size_t j = i + 1; j < s.obstacles.size(); ++j)
      overlaps += intersects(s.obstacles[i], s.obstacles[j]);
  EXPECT_GT(overlaps, 0);
}

TEST(RandomScene, GoalFacesTheGivenDirection) {
  for (const Vec2& v : {Vec2(1, 0), Vec2(-1, 2), Vec2(0.3, -0.7), Vec2(-5, -5)}) {
    RandomSceneOptions o;
    o.velocity = v;
    o.goal_min_facing = 0.9;
    o.goal_fraction = 0.25;
    for (const std::uint64_t seed : {11u, 12u}) {
      const RandomScene s = generateScene(200, seed, o);
      expectGoalOnFacingBoundaryEdge(s, v, 0.9);
      const Segment& g = s.goal.segments[0];
      const BoundaryEdge& e = s.cspace.boundaryEdges()[s.goal_edge];
      // The middle quarter of the edge (to the 2^-10 rounding of its end points).
      EXPECT_NEAR((g.b - g.a).norm() / (e.b - e.a).norm(), 0.25, 2e-3);
      EXPECT_NEAR((0.5 * (g.a + g.b) - 0.5 * (e.a + e.b)).norm(), 0.0, 1e-9);
    }
  }
  // The whole edge, with end points exactly the obstacle's vertices.
  RandomSceneOptions whole;
  whole.goal_fraction = 1.0;
  const RandomScene s = generateScene(50, 5, whole);
  const BoundaryEdge& e = s.cspace.boundaryEdges()[s.goal_edge];
  EXPECT_EQ(s.goal.segments[0].a, e.a);
  EXPECT_EQ(s.goal.segments[0].b, e.b);
}

TEST(RandomScene, DeterministicForASeed) {
  RandomSceneOptions o;
  o.overlapping = true;
  for (const bool overlapping : {false, true}) {
    o.overlapping = overlapping;
    const RandomScene a = generateScene(250, 42, o), b = generateScene(250, 42, o);
    const RandomScene c = generateScene(250, 43, o);
    ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
    for (std::size_t i = 0; i < a.obstacles.size(); ++i)
      EXPECT_EQ(a.obstacles[i].vertices(), b.obstacles[i].vertices());
    EXPECT_EQ(a.bounds.hi(), b.bounds.hi());
    EXPECT_EQ(a.goal.segments[0].a, b.goal.segments[0].a);
    EXPECT_EQ(a.goal.segments[0].b, b.goal.segments[0].b);
    EXPECT_EQ(a.goal_edge, b.goal_edge);
    EXPECT_NE(a.obstacles[0].vertices(), c.obstacles[0].vertices());
  }
}

TEST(RandomScene, DensityIsConstantAsTheSceneGrows) {
  // Bounds area per edge stays put (the side grows like √n), within the grid's rounding.
  const RandomScene small = generateScene(400, 3), large = generateScene(6400, 3);
  const double a = small.bounds.area() / 400, b = large.bounds.area() / 6400;
  EXPECT_NEAR(b / a, 1.0, 0.15);
  EXPECT_NEAR(large.bounds.width() / small.bounds.width(), 4.0, 0.4);
  // So does the fraction of the bounds covered by obstacles.
  const double cover_small = small.cspace.cObstacles().area() / small.bounds.area();
  const double cover_large = large.cspace.cObstacles().area() / large.bounds.area();
  EXPECT_NEAR(cover_large / cover_small, 1.0, 0.15);
}

TEST(RandomScene, ConvexFractionControlsShapes) {
  RandomSceneOptions o;
  o.convex_fraction = 0.0;
  for (const Polygon& p : generateScene(400, 9, o).obstacles)
    EXPECT_EQ(p.isConvex(), p.size() == 3) << p.size() << " vertices";
  o.convex_fraction = 1.0;
  for (const Polygon& p : generateScene(400, 9, o).obstacles) EXPECT_TRUE(p.isConvex());
}

TEST(RandomScene, RejectsBadInput) {
  EXPECT_THROW(generateScene(2, 1), InputError);
  const auto bad = [](auto edit) {
    RandomSceneOptions o;
    edit(o);
    std::string why;
    EXPECT_FALSE(o.isValid(&why));
    EXPECT_FALSE(why.empty());
    EXPECT_THROW(generateScene(20, 1, o), InputError);
  };
  bad([](RandomSceneOptions& o) { o.velocity = Vec2::Zero(); });
  bad([](RandomSceneOptions& o) { o.cell = 0.0; });
  bad([](RandomSceneOptions& o) { o.occupancy = 1.5; });
  bad([](RandomSceneOptions& o) { o.max_radius = 0.6; });
  bad([](RandomSceneOptions& o) {
    o.min_radius = 0.3;
    o.max_radius = 0.2;
  });
  bad([](RandomSceneOptions& o) { o.convex_fraction = -0.1; });
  bad([](RandomSceneOptions& o) { o.goal_min_facing = 1.0; });
  bad([](RandomSceneOptions& o) { o.goal_fraction = 0.0; });
  EXPECT_TRUE(RandomSceneOptions{}.isValid());
}

TEST(RandomScene, OtherScales) {
  RandomSceneOptions o;
  o.cell = 0.013;
  const RandomScene s = generateScene(120, 4, o);
  EXPECT_NEAR(s.bounds.width(), o.cell * std::ceil(std::sqrt(std::ceil(s.obstacles.size() / 0.7))),
              1e-8);  // the bounds are rounded to the vertex grid (2^-27 here)
  expectGoalOnFacingBoundaryEdge(s, o.velocity, 0.0);
}

}  // namespace
}  // namespace viscon
