// The filtered arrangement (SubdivisionMode::kFiltered, the default) against the plain
// exact sweep (BackprojectionOptions::reference_arrangement) on random scenes: the same
// arrangement (cell counts), the same strong and weak sets (exact symmetric difference of
// zero area), the same boundary pieces (the same doubles) and classification. Scenes cover
// double input (point robot), rational input (a triangle robot's Minkowski sums,
// overlapping C-obstacles, regions cut by rotated polygons) and the contact, stick,
// crossing and region predicates with early-firing zones. Most cases take the insertion
// of rays into the first arrangement (Subdivision::raysInserted), the rest a second sweep.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "viscon/geometry/subdivision.h"
#include "viscon/planning/backprojection.h"
#include "viscon/planning/random_scene.h"

namespace viscon {
namespace {

struct Case {
  const CSpace* cspace;
  MotionModel motion;
  Termination term;
  Goal goal;
  BackprojectionOptions options;
  std::string name;
};

// Cases whose rays the filtered arrangement inserted without a second sweep, of all
// compared: the comparison must cover the insertion, not only two sweeps.
struct Coverage {
  int inserted = 0, cases = 0;
  ~Coverage() { EXPECT_GE(2 * inserted, cases) << inserted << " of " << cases << " inserted"; }
};

void expectSame(const Case& c, Coverage& coverage) {
  SCOPED_TRACE(c.name);
  BackprojectionOptions ref = c.options;
  ref.reference_arrangement = true;
  const Backprojection fast = backproject(*c.cspace, c.motion, c.term, c.goal, c.options);
  const Backprojection slow = backproject(*c.cspace, c.motion, c.term, c.goal, ref);
  EXPECT_FALSE(slow.stats.rays_inserted);
  coverage.inserted += fast.stats.rays_inserted;
  ++coverage.cases;
  EXPECT_EQ(fast.stats.rays, slow.stats.rays);
  EXPECT_EQ(fast.stats.faces, slow.stats.faces);
  EXPECT_EQ(fast.stats.edges, slow.stats.edges);
  EXPECT_EQ(fast.stats.vertices, slow.stats.vertices);
  const double scale = 1.0;
  EXPECT_LE(fast.strong.difference(slow.strong).area(), 1e-12 * scale);
  EXPECT_LE(slow.strong.difference(fast.strong).area(), 1e-12 * scale);
  EXPECT_LE(fast.weak.difference(slow.weak).area(), 1e-12 * scale);
  EXPECT_LE(slow.weak.difference(fast.weak).area(), 1e-12 * scale);
  EXPECT_NEAR(fast.strong.area(), slow.strong.area(), 1e-12);
  ASSERT_EQ(fast.boundary.size(), slow.boundary.size());
  std::size_t good_fast = 0, good_slow = 0, goal_fast = 0, goal_slow = 0;
  for (std::size_t i = 0; i < fast.boundary.size(); ++i) {
    good_fast += fast.boundary[i].good;
    good_slow += slow.boundary[i].good;
    goal_fast += fast.boundary[i].goal;
    goal_slow += slow.boundary[i].goal;
    // Both round the exact vertices to the same doubles.
    EXPECT_EQ(fast.boundary[i].segment.a, slow.boundary[i].segment.a);
    EXPECT_EQ(fast.boundary[i].segment.b, slow.boundary[i].segment.b);
    EXPECT_EQ(fast.boundary[i].good, slow.boundary[i].good);
  }
  EXPECT_EQ(good_fast, good_slow);
  EXPECT_EQ(goal_fast, goal_slow);
}

Vec2 direction(double angle) { return Vec2(std::cos(angle), std::sin(angle)); }

// A goal on the middle half of the longest obstacle edge of the free-space boundary that v
// pushes into (exact doubles on the edge are not needed: within the tolerance suffices).
std::optional<Segment> facingGoal(const CSpace& cspace, const Vec2& v) {
  std::optional<Segment> best;
  double length = 0.0;
  for (const BoundaryEdge& e : cspace.boundaryEdges()) {
    if (e.kind != BoundaryEdge::kObstacle || e.normal.dot(v.normalized()) > -0.2) continue;
    const double l = (e.b - e.a).norm();
    if (l <= length) continue;
    length = l;
    best = Segment{e.a + 0.25 * (e.b - e.a), e.a + 0.75 * (e.b - e.a)};
  }
  return best;
}

TEST(BackprojectionFiltered, MatchesTheReferenceSweepOnPointRobotScenes) {
  Coverage coverage;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    RandomSceneOptions o;
    o.velocity = direction(-std::numbers::pi / 2 + 0.3 * static_cast<double>(seed % 5) - 0.6);
    o.overlapping = seed % 3 == 0;
    const RandomScene scene = generateScene(40 + 15 * seed, seed, o);
    for (const StopOn on : {StopOn::kContact, StopOn::kStick}) {
      Case c{&scene.cspace, {}, {}, scene.goal, {}, ""};
      c.motion.velocity = o.velocity;
      c.motion.cone_half_angle = (3.0 + static_cast<double>(seed)) * std::numbers::pi / 180.0;
      // Sticking on the goal needs friction; first contacts are tried with and without.
      c.motion.friction = on == StopOn::kStick ? 0.8 : seed % 2 == 0 ? 0.0 : 0.3;
      c.term.on = on;
      c.name = "seed " + std::to_string(seed) + (on == StopOn::kContact ? " contact" : " stick");
      expectSame(c, coverage);
    }
  }
}

TEST(BackprojectionFiltered, MatchesTheReferenceSweepWithRationalVertices) {
  Coverage coverage;
  // A triangle robot with decimal coordinates: its C-obstacles' vertices are sums of
  // doubles, and overlapping ones meet at rational points.
  const Polygon robot({Vec2(-0.1, -0.07), Vec2(0.13, -0.05), Vec2(0.01, 0.11)});
  for (std::uint64_t seed = 21; seed <= 28; ++seed) {
    RandomSceneOptions o;
    o.overlapping = seed % 2 == 0;
    o.velocity = direction(-std::numbers::pi / 2 + 0.2 * static_cast<double>(seed % 4));
    const RandomScene scene = generateScene(30 + 10 * (seed - 20), seed, o);
    const CSpace cspace(scene.bounds, scene.obstacles, robot);
    const auto goal = facingGoal(cspace, o.velocity);
    ASSERT_TRUE(goal.has_value());
    Case c{&cspace, {}, {}, {}, {}, "rational seed " + std::to_string(seed)};
    c.motion.velocity = o.velocity;
    c.motion.cone_half_angle = 7.0 * std::numbers::pi / 180.0;
    c.motion.friction = 0.2;
    c.term.on = StopOn::kContact;
    c.goal.segments.push_back(*goal);
    expectSame(c, coverage);
  }
}

TEST(BackprojectionFiltered, MatchesTheReferenceSweepForCrossingsRegionsAndZones) {
  Coverage coverage;
  for (std::uint64_t seed = 31; seed <= 36; ++seed) {
    const RandomScene scene = generateScene(60, seed);
    const Box& b = scene.bounds;
    const Vec2 lo = b.lo(), ext = b.hi() - b.lo();
    const auto at = [&](double u, double v) { return Vec2(lo.x() + u * ext.x(), lo.y() + v * ext.y()); };
    // A rotated square cut by the bounds: a region with rational vertices.
    std::vector<Vec2> diamond;
    for (int k = 0; k < 4; ++k)
      diamond.push_back(at(0.5, 0.3) + 0.23 * ext.minCoeff() *
                                           direction(0.37 + k * std::numbers::pi / 2));
    const PolygonSet rotated = PolygonSet(Polygon(diamond)).intersection(scene.cspace.free());

    // Crossing a free-space segment, with the rotated region as an early-firing zone
    // allowed only in its left half.
    Case crossing{&scene.cspace, {}, {}, {}, {}, "crossing seed " + std::to_string(seed)};
    crossing.motion.velocity = Vec2(0.1, -1.0);
    crossing.motion.cone_half_angle = 0.1;
    crossing.term.on = StopOn::kCrossing;
    crossing.goal.segments.push_back({at(0.2, 0.31), at(0.8, 0.29)});
    const PolygonSet left(Box(lo, at(0.5, 1.0)));
    crossing.options.early_firing.push_back({rotated, rotated.intersection(left)});
    expectSame(crossing, coverage);

    // Entering a region (sensed position): watched region = the rotated one, goal = its part
    // left of the middle.
    Case region{&scene.cspace, {}, {}, {}, {}, "region seed " + std::to_string(seed)};
    region.motion.velocity = Vec2(-0.2, -1.0);
    region.motion.cone_half_angle = 0.12;
    region.motion.friction = 0.1;
    region.term.on = StopOn::kRegion;
    region.term.region = rotated;
    region.goal.region = rotated.intersection(left);
    if (!region.goal.region.empty()) expectSame(region, coverage);
  }
}

}  // namespace
}  // namespace viscon

namespace viscon {
namespace {

// A deadline stops the arrangement's sweep part way (CGAL's sweep is ended by its visitor,
// so nothing leaks: the sanitizer build checks that) with SubdivisionCancelled; without one
// the same input gives the full grid of 150 × 150 crossings.
TEST(SubdivisionDeadline, StopsTheSweepPartWay) {
  std::vector<LabeledSegment> grid;
  for (int i = 0; i < 150; ++i) {
    const double t = -1.0 + 2.0 * (i + 0.5) / 150.0;
    grid.push_back({Segment{Vec2(-1.0, t), Vec2(1.0, t + 1e-3)}, 0});
    grid.push_back({Segment{Vec2(t, -1.0), Vec2(t - 1e-3, 1.0)}, 1});
  }
  const auto soon = std::chrono::steady_clock::now() + std::chrono::milliseconds(2);
  EXPECT_THROW(Subdivision({}, grid, SubdivisionMode::kFiltered, soon), SubdivisionCancelled);
  const Subdivision whole({}, grid);
  EXPECT_EQ(whole.vertexCount(), 4u * 150u + 150u * 150u);
  const auto past = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_THROW(whole.withRays({}, past), SubdivisionCancelled);
}

}  // namespace
}  // namespace viscon
