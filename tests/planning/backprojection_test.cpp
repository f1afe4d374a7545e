// Hand-checked backprojections: closed-form areas and shapes (DESIGN §6, issue oracles).
#include "viscon/planning/backprojection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "viscon/common/error.h"

namespace viscon {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

MotionModel down(double theta_deg, double mu = 0.0) {
  MotionModel m;
  m.velocity = Vec2(0.0, -1.0);
  m.cone_half_angle = theta_deg * kDeg;
  m.friction = mu;
  return m;
}

// A free-space goal segment of length L with no obstacles: every trajectory from inside the
// triangle on it with apex at height L / (2 tan θ) crosses it; nothing else does.
TEST(Backprojection, FreeSpaceSegmentGivesTriangle) {
  // Bounds large enough for the tallest triangle (θ = 2°: h = 28.6).
  const CSpace cs(Box(Vec2(-40, -40), Vec2(40, 40)), {}, std::nullopt);
  for (const double theta : {2.0, 10.0, 30.0}) {
    const double L = 2.0;
    Goal goal;
    goal.segments.push_back(Segment{Vec2(-L / 2, 0.0), Vec2(L / 2, 0.0)});
    Termination term;
    term.on = StopOn::kCrossing;
    const Backprojection b = backproject(cs, down(theta), term, goal);
    const double h = L / (2.0 * std::tan(theta * kDeg));
    EXPECT_NEAR(b.strong.area(), L * h / 2.0, 1e-9 * L * h) << "theta " << theta;
    EXPECT_TRUE(b.strong.contains(Vec2(0.0, h * 0.999)));
    EXPECT_FALSE(b.strong.contains(Vec2(0.0, h * 1.001)));
    EXPECT_FALSE(b.strong.contains(Vec2(0.0, -0.01)));
    // Weak: the strip above the segment widened by the cone, up to the bounds.
    EXPECT_TRUE(b.weak.contains(Vec2(0.0, 39.0)));
    EXPECT_TRUE(b.weak.contains(Vec2(L / 2 + 0.5 * 39.0 * std::tan(theta * kDeg), 39.0)));
    EXPECT_FALSE(b.weak.contains(Vec2(L / 2 + 1.5 * 39.0 * std::tan(theta * kDeg), 39.0)));
  }
}

// A block with a hole open at the top, hole width w between x = ±w/2, bottom at y = 0.5,
// rim at y = 1.
Polygon blockWithHole(double w) {
  return Polygon(
      {{-1, 0}, {1, 0}, {1, 1}, {w / 2, 1}, {w / 2, 0.5}, {-w / 2, 0.5}, {-w / 2, 1}, {-1, 1}});
}

// Frictionless peg-in-hole, terminated by sticking, goal the hole bottom, command straight
// down: the hole itself plus the triangle above it bounded by the reversed cone rays from
// the two rim corners (apex w / (2 tan θ) above the rim).
TEST(Backprojection, FrictionlessPegInHoleTriangle) {
  const double w = 0.2;
  const CSpace cs(Box(Vec2(-2, -0.5), Vec2(2, 3)), {blockWithHole(w)}, std::nullopt);
  Goal goal;
  goal.segments.push_back(Segment{Vec2(-w / 2, 0.5), Vec2(w / 2, 0.5)});
  Termination term;
  term.on = StopOn::kStick;
  for (const double theta : {5.0, 15.0}) {
    const Backprojection b = backproject(cs, down(theta), term, goal);
    const double h = w / (2.0 * std::tan(theta * kDeg));
    EXPECT_NEAR(b.strong.area(), w * 0.5 + w * h / 2.0, 1e-9) << "theta " << theta;
    EXPECT_TRUE(b.strong.contains(Vec2(0.0, 1.0 + 0.99 * h)));
    EXPECT_FALSE(b.strong.contains(Vec2(0.0, 1.0 + 1.01 * h)));
    EXPECT_TRUE(b.strong.contains(Vec2(0.09, 0.6)));  // inside the hole, near a wall
    EXPECT_FALSE(b.strong.contains(Vec2(0.5, 1.2)));  // above the top face: sticks there
    // The contact modes: the bottom can stick, the walls slide down or leave.
    int bottom = 0, walls = 0;
    for (const BoundaryPiece& p : b.boundary) {
      if (p.goal) {
        ++bottom;
        EXPECT_TRUE(p.modes.can_stick);
        EXPECT_TRUE(p.good);
      }
      if (std::abs(std::abs(p.segment.a.x()) - w / 2) < 1e-12 &&
          std::abs(p.segment.a.x() - p.segment.b.x()) < 1e-12) {
        ++walls;
        EXPECT_FALSE(p.modes.can_stick);
        EXPECT_TRUE(p.modes.can_leave);
        EXPECT_TRUE(p.good);
      }
    }
    EXPECT_GE(bottom, 1);
    EXPECT_GE(walls, 2);
  }
}

// With the first-contact predicate, the walls end the motion: only the triangle on the
// bottom from which the whole cone reaches it remains (apex w / (2 tan θ) above it).
TEST(Backprojection, PegInHoleFirstContact) {
  const double w = 0.2;
  const CSpace cs(Box(Vec2(-2, -0.5), Vec2(2, 3)), {blockWithHole(w)}, std::nullopt);
  Goal goal;
  goal.segments.push_back(Segment{Vec2(-w / 2, 0.5), Vec2(w / 2, 0.5)});
  Termination term;
  term.on = StopOn::kContact;
  const double theta = 15.0;
  const Backprojection b = backproject(cs, down(theta), term, goal);
  const double h = w / (2.0 * std::tan(theta * kDeg));
  ASSERT_LT(h, 0.5);
  EXPECT_NEAR(b.strong.area(), w * h / 2.0, 1e-9);
}

// A V-shaped funnel above a flat goal: with little friction, motion slides down the slopes
// into the goal; friction above the slope's critical value turns the slopes into sticking
// edges, and the points above them drop out of the backprojection.
TEST(Backprojection, FrictionTurnsSlidingIntoSticking) {
  const Polygon funnel({{-2, 0}, {2, 0}, {2, 2}, {0.2, 0.5}, {-0.2, 0.5}, {-2, 2}});
  const CSpace cs(Box(Vec2(-3, -1), Vec2(3, 4)), {funnel}, std::nullopt);
  Goal goal;
  goal.segments.push_back(Segment{Vec2(-0.2, 0.5), Vec2(0.2, 0.5)});
  Termination term;
  term.on = StopOn::kStick;
  const double slope = std::atan2(1.5, 1.8);  // 39.8°
  const double theta = 5.0;
  const double mu_crit = std::tan(slope - theta * kDeg);
  const Vec2 above_slope(1.0, 1.6);
  const Backprojection slide = backproject(cs, down(theta, 0.3), term, goal);
  EXPECT_TRUE(slide.strong.contains(above_slope));
  const Backprojection stick = backproject(cs, down(theta, mu_crit * 1.05), term, goal);
  EXPECT_FALSE(stick.strong.contains(above_slope));
  EXPECT_LT(stick.strong.area(), slide.strong.area());
  bool slope_sticks = false;
  for (const BoundaryPiece& p : stick.boundary)
    if (p.segment.a.y() > 0.6 && p.mode == ContactMode::kStick) slope_sticks = true;
  EXPECT_TRUE(slope_sticks);
  // Just below the critical friction the slopes still slide.
  const Backprojection below = backproject(cs, down(theta, mu_crit * 0.95), term, goal);
  EXPECT_TRUE(below.strong.contains(above_slope));
}

TEST(Backprojection, RegionGoal) {
  const CSpace cs(Box(Vec2(-10, -10), Vec2(10, 10)), {}, std::nullopt);
  Goal goal;
  goal.region = PolygonSet(Polygon::rectangle(Box(Vec2(-1, -1), Vec2(1, 1))));
  Termination term;
  term.on = StopOn::kRegion;
  const double theta = 10.0;
  const Backprojection b = backproject(cs, down(theta), term, goal);
  // The square plus the triangle above its top edge.
  const double h = 2.0 / (2.0 * std::tan(theta * kDeg));
  EXPECT_NEAR(b.strong.area(), 4.0 + 2.0 * h / 2.0, 1e-9);
}

TEST(Backprojection, RejectsBadInput) {
  const CSpace cs(Box(Vec2(-2, -0.5), Vec2(2, 3)), {blockWithHole(0.2)}, std::nullopt);
  Goal goal;
  goal.segments.push_back(Segment{Vec2(-0.5, 2.0), Vec2(0.5, 2.0)});  // in free space
  Termination term;
  term.on = StopOn::kStick;
  EXPECT_THROW(backproject(cs, down(5.0), term, goal), InputError);
  goal.segments = {Segment{Vec2(0, 0.5), Vec2(0, 0.5)}};
  EXPECT_THROW(backproject(cs, down(5.0), term, goal), InputError);
  goal.segments = {Segment{Vec2(-0.1, 0.5), Vec2(0.1, 0.5)}};
  MotionModel bad = down(95.0);
  EXPECT_THROW(backproject(cs, bad, term, goal), InputError);
}

// Release (contact lost) on a unit box [0,1]², frictionless, command at 100° ± 5°: from the
// right of the box every trajectory meets the side x = 1 between its corners, slides up and
// loses contact at the convex corner (1, 1). From (1 + a, y) it meets the side at
// y + a·r with r = dy/|dx| anywhere in [cot 15°, cot 5°], so the strong set is the triangle
// a >= 0, y + a·cot 5° <= 1, y + a·cot 15° >= 0: base 1 on the side, apex at
// a* = 1 / (cot 5° − cot 15°).
TEST(Backprojection, ReleaseAtConvexCornerGivesTriangle) {
  const CSpace cs(Box(Vec2(-3, -3), Vec2(3, 3)), {Polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}})},
                  std::nullopt);
  MotionModel m;
  m.velocity = Vec2(std::cos(100 * kDeg), std::sin(100 * kDeg));
  m.cone_half_angle = 5 * kDeg;
  Termination term;
  term.on = StopOn::kRelease;
  Goal goal;
  goal.points = {Vec2(1, 1)};
  const Backprojection b = backproject(cs, m, term, goal);
  const double cot5 = 1 / std::tan(5 * kDeg), cot15 = 1 / std::tan(15 * kDeg);
  const double apex = 1 / (cot5 - cot15);
  EXPECT_NEAR(b.strong.area(), 0.5 * apex, 1e-9);
  EXPECT_TRUE(b.strong.contains(Vec2(1.05, 0.3)));
  EXPECT_FALSE(b.strong.contains(Vec2(1.05, 1 - 0.05 * cot5 + 0.01)));
  EXPECT_FALSE(b.strong.contains(Vec2(1.05, -0.05 * cot15 - 0.01)));
  // The side is good (it slides up to the corner), the top is not (the cone leaves it at
  // once, away from G), and so is the corner itself. So is the lower corner: a slide along
  // the bottom is feasible there too, but the damper takes the faster slide, up the side
  // (speed sin φ ≥ 0.96 against |cos φ| ≤ 0.26).
  bool side_good = false, top_good = false;
  for (const BoundaryPiece& p : b.boundary) {
    const Vec2 mid = 0.5 * (p.segment.a + p.segment.b);
    if (std::abs(mid.x() - 1) < 1e-9 && mid.y() > 0 && mid.y() < 1) side_good = side_good || p.good;
    if (std::abs(mid.y() - 1) < 1e-9 && mid.x() > 0 && mid.x() < 1) top_good = top_good || p.good;
  }
  EXPECT_TRUE(side_good);
  EXPECT_FALSE(top_good);
  const auto has = [&](const Vec2& q) {
    for (const Vec2& v : b.good_vertices)
      if ((v - q).norm() < 1e-9) return true;
    return false;
  };
  EXPECT_TRUE(has(Vec2(1, 1)));
  EXPECT_TRUE(has(Vec2(1, 0)));
  // With the release required at (0, 0) instead: from below the box every trajectory meets
  // the bottom, slides left and leaves at (0, 0); from the right of the box none succeeds.
  goal.points = {Vec2(0, 0)};
  const Backprojection other = backproject(cs, m, term, goal);
  EXPECT_TRUE(other.strong.contains(Vec2(0.5, -0.5)));
  EXPECT_FALSE(other.strong.contains(Vec2(1.05, 0.3)));
  EXPECT_FALSE(other.strong.contains(Vec2(0.5, 1.5)));
}

// Release with lift-off on an edge: command straight up ± 5° on the side x = 1 of the box.
// Some velocities leave the side at once, so from the side the release ends on it (goal:
// the whole side, closed); from free space some trajectories never touch it (they go up to
// the bounds), so no face succeeds.
TEST(Backprojection, ReleaseLiftOffOnEdge) {
  const CSpace cs(Box(Vec2(-3, -3), Vec2(3, 3)), {Polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}})},
                  std::nullopt);
  MotionModel m;
  m.velocity = Vec2(0, 1);
  m.cone_half_angle = 5 * kDeg;
  Termination term;
  term.on = StopOn::kRelease;
  Goal goal;
  goal.segments = {Segment{Vec2(1, 0), Vec2(1, 1)}};
  const Backprojection b = backproject(cs, m, term, goal);
  EXPECT_EQ(b.strong.area(), 0.0);
  bool side_good = false;
  for (const BoundaryPiece& p : b.boundary)
    if (std::abs(p.segment.a.x() - 1) < 1e-9 && std::abs(p.segment.b.x() - 1) < 1e-9)
      side_good = side_good || p.good;
  EXPECT_TRUE(side_good);
  // A goal point mid-edge that is not on an edge is rejected.
  Goal off;
  off.points = {Vec2(2, 2)};
  EXPECT_THROW(backproject(cs, m, term, off), InputError);
}

// A deadline that has passed stops the construction with BackprojectionCancelled; one in
// the future changes nothing.
TEST(Backprojection, DeadlineCancels) {
  const CSpace cs(Box(Vec2(-2, -0.5), Vec2(2, 3)), {blockWithHole(0.2)}, std::nullopt);
  Goal goal;
  goal.segments.push_back(Segment{Vec2(-0.1, 0.5), Vec2(0.1, 0.5)});
  Termination term;
  term.on = StopOn::kStick;
  BackprojectionOptions late;
  late.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_THROW(backproject(cs, down(5), term, goal, late), BackprojectionCancelled);
  BackprojectionOptions early;
  early.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  EXPECT_NEAR(backproject(cs, down(5), term, goal, early).strong.area(),
              backproject(cs, down(5), term, goal).strong.area(), 1e-12);
}

}  // namespace
}  // namespace viscon
