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

}  // namespace
}  // namespace viscon
