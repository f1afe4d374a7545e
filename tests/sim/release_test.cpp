// The release predicate in the model world (StopOn::kRelease, MotionTask): closed-form
// lift-off points, a start in contact, sticking and the bounds as failures, and the
// adversary's policies.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/sim_scenes.h"
#include "viscon/common/error.h"
#include "viscon/sim/adversary.h"
#include "viscon/sim/model_world.h"

namespace viscon {
namespace {

using namespace sim_test;

// BlockScene (sim_scenes.h): the block [2, 8] × [1, 3] in [0, 10]².

Goal goalPoints(std::vector<Vec2> points) {
  Goal g;
  g.points = std::move(points);
  return g;
}

// Down-right at 45° with a cone of 20°: every direction pushes into the top (d·n < 0) and
// slides toward the corner, and every one leaves there (d·n_side = d_x > 0).
TEST(Release, FiresExactlyAtTheConvexCornerPastWhichTheBlockEnds) {
  const BlockScene s;
  const Vec2 corner(8, 3);
  for (const double mu : {0.0, 0.3}) {
    const MotionModel m = motionOf({1, -1}, 20 * kDeg, mu);
    const MotionTask task(s.world, m, stopOn(StopOn::kRelease), goalPoints({corner}));
    for (const double c : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
      SCOPED_TRACE("mu " + std::to_string(mu) + ", s " + std::to_string(c));
      ConstantPolicy policy(c);
      const Vec2 start(3, 5);
      const Outcome out = task.run(start, policy);
      ASSERT_EQ(out.status, RunStatus::kGoal) << out.briefReport();
      EXPECT_EQ(out.point, corner);  // the vertex itself, not a rounded point near it
      EXPECT_EQ(out.contact.edge, s.top);
      EXPECT_EQ(out.contact.next, s.right);
      // Free flight of 2 / −d_y to the top, then a slide at |d·t| − μ|d·n| to the corner.
      const Vec2 d = rotated(m.velocity.normalized(), c * m.cone_half_angle);
      const double t_flight = 2.0 / -d.y();
      const double x_hit = start.x() + t_flight * d.x();
      const double t_slide = (corner.x() - x_hit) / (d.x() - mu * -d.y());
      EXPECT_NEAR(out.time, t_flight + t_slide, 1e-12);
      EXPECT_EQ(out.events, 3u);  // the touch, the corner, the lift-off
    }
    // Policies that switch, at random times too: the same lift-off point.
    SwitchingPolicy switching(-1.0, 1.0, {1.0, 2.5, 4.0});
    EXPECT_EQ(task.run({3, 5}, switching).point, corner);
    RandomPolicy random(17, 0.3);
    EXPECT_EQ(task.run({3, 5}, random).point, corner);
    // Nothing in the adversary's battery lifts it off elsewhere.
    EXPECT_FALSE(findFailure(task, {3, 5}).has_value());
  }
  // The same motion with a goal on the top only: the corner is its end point, in the goal;
  // a goal short of the corner is missed.
  const MotionModel m = motionOf({1, -1}, 20 * kDeg);
  ConstantPolicy centre(0.0);
  EXPECT_EQ(MotionTask(s.world, m, stopOn(StopOn::kRelease), goalSegments({{{5, 3}, {8, 3}}}))
                .run({3, 5}, centre)
                .status,
            RunStatus::kGoal);
  const Outcome short_of =
      MotionTask(s.world, m, stopOn(StopOn::kRelease), goalSegments({{{5, 3}, {7.5, 3}}}))
          .run({3, 5}, centre);
  EXPECT_EQ(short_of.status, RunStatus::kOutsideGoal);
  EXPECT_EQ(short_of.point, corner);
}

// A motion that starts on the top and whose direction points away from it lifts off at once.
TEST(Release, AStartInContactThatPointsAwayFiresAtOnce) {
  const BlockScene s;
  const MotionTask up(s.world, motionOf({0.2, 1}, 10 * kDeg), stopOn(StopOn::kRelease),
                      goalSegments({{{4, 3}, {6, 3}}}));
  for (const double c : {-1.0, 0.0, 1.0}) {
    ConstantPolicy policy(c);
    const Outcome out = up.run({5, 3}, policy);
    ASSERT_EQ(out.status, RunStatus::kGoal) << out.briefReport();
    EXPECT_EQ(out.point, Vec2(5, 3));
    EXPECT_EQ(out.time, 0.0);
    EXPECT_EQ(out.contact.edge, s.top);
  }
  // Where a previous run stopped (told its contact): at the corner, moving right leaves it.
  const MotionTask away(s.world, motionOf({1, 0.1}, 5 * kDeg), stopOn(StopOn::kRelease),
                        goalPoints({{8, 3}}));
  RunContext context;
  context.contact = Contact{s.top, s.right};
  ConstantPolicy centre(0.0);
  const Outcome at_corner = away.run({8, 3}, centre, {}, context);
  EXPECT_EQ(at_corner.status, RunStatus::kGoal) << at_corner.briefReport();
  EXPECT_EQ(at_corner.time, 0.0);
  // A start in free space whose flight never touches an obstacle does not release: it
  // reaches the workspace bounds, a failure.
  const Outcome never = up.run({5, 5}, centre);
  EXPECT_EQ(never.status, RunStatus::kBounds);
  EXPECT_NEAR(never.point.y(), 10.0, 1e-12);
}

// Pushed straight into the top inside the friction cone (φ = atan 0.5 ≈ 26.6° > θ = 10°):
// it sticks where it lands and the release predicate never fires.
TEST(Release, StickingIsAFailure) {
  const BlockScene s;
  const MotionTask task(s.world, motionOf({0, -1}, 10 * kDeg, 0.5), stopOn(StopOn::kRelease),
                        goalSegments({{{2, 3}, {8, 3}}}));
  ConstantPolicy centre(0.0);
  const Outcome out = task.run({5, 6}, centre);
  EXPECT_EQ(out.status, RunStatus::kStuck) << out.briefReport();
  EXPECT_NEAR((out.point - Vec2(5, 3)).norm(), 0.0, 1e-12);
  // Switching between the extremes changes nothing: no direction of the cone moves it.
  SwitchingPolicy switching(-1.0, 1.0, {4.0, 6.0});
  EXPECT_EQ(task.run({5, 6}, switching).status, RunStatus::kStuck);
  // And the adversary finds that failure from anywhere above the top.
  const auto failure = findFailure(task, {3.5, 7});
  ASSERT_TRUE(failure.has_value());
  EXPECT_EQ(failure->outcome.status, RunStatus::kStuck);
}

// The top's tangent inside the cone (v* = +x, θ = 10°): the right extreme pushes into the
// top and slides along it, the left one lifts off. Switching from one to the other releases
// mid-edge, exactly where the switch happens.
TEST(Release, TheConeLetsItLiftOffMidEdge) {
  const BlockScene s;
  const double theta = 10 * kDeg;
  const MotionModel m = motionOf({1, 0}, theta);
  const Vec2 corner(8, 3);
  const MotionTask task(s.world, m, stopOn(StopOn::kRelease), goalPoints({corner}));
  for (const double t_switch : {0.5, 1.0, 3.0}) {
    SwitchingPolicy policy(-1.0, 1.0, {t_switch});
    const Outcome out = task.run({3, 3}, policy);
    // Sliding at |d·t| = cos θ (μ = 0) until the switch, lifting off there.
    const Vec2 lift(3 + t_switch * std::cos(theta), 3);
    ASSERT_EQ(out.status, RunStatus::kOutsideGoal) << out.briefReport();
    EXPECT_NEAR((out.point - lift).norm(), 0.0, 1e-12);
    EXPECT_NEAR(out.time, t_switch, 1e-12);
    EXPECT_EQ(out.contact.edge, s.top);
  }
  // Held at the right extreme throughout, it reaches the corner (5 / cos θ later).
  ConstantPolicy right(-1.0);
  const Outcome out = task.run({3, 3}, right);
  EXPECT_EQ(out.status, RunStatus::kGoal);
  EXPECT_EQ(out.point, corner);
  EXPECT_NEAR(out.time, 5 / std::cos(theta), 1e-12);
  // The adversary finds a policy that lifts off short of the corner.
  const auto failure = findFailure(task, {3, 3});
  ASSERT_TRUE(failure.has_value());
  EXPECT_EQ(failure->outcome.status, RunStatus::kOutsideGoal);
  EXPECT_NEAR(failure->outcome.point.y(), 3.0, 1e-12);
  EXPECT_LT(failure->outcome.point.x(), 8.0);
  // With friction it may first stick, then lift off where it stuck when the cone turns
  // away: v* down-right at 45°, θ = 50°, μ = 0.2; s = −1 is 5° off −n (sticks), s = +1
  // points 5° above the top (leaves).
  const MotionTask sticky(s.world, motionOf({1, -1}, 50 * kDeg, 0.2), stopOn(StopOn::kRelease),
                          goalSegments({{{4, 3}, {6, 3}}}));
  SwitchingPolicy stick_then_leave(-1.0, 1.0, {3.0});
  const Outcome later = sticky.run({5, 3}, stick_then_leave);
  ASSERT_EQ(later.status, RunStatus::kGoal) << later.briefReport();
  EXPECT_EQ(later.point, Vec2(5, 3));
  EXPECT_EQ(later.time, 3.0);
  EXPECT_EQ(later.switches, 1u);
}

// Sliding along a top that ends at the workspace bounds: the vertex there touches the
// bounds, a failure as always.
TEST(Release, TouchingTheBoundsFails) {
  const CSpace cs = pointSpace(Box({0, 0}, {10, 10}), {Polygon::rectangle(Box({2, 1}, {10, 3}))});
  const ModelWorld world(cs);
  const MotionTask task(world, motionOf({1, -1}, 20 * kDeg), stopOn(StopOn::kRelease),
                        goalSegments({{{2, 3}, {10, 3}}}));
  ConstantPolicy centre(0.0);
  const Outcome out = task.run({3, 5}, centre);
  EXPECT_EQ(out.status, RunStatus::kBounds) << out.briefReport();
  EXPECT_EQ(out.point, Vec2(10, 3));
}

TEST(Release, RejectsAGoalPointThatIsNotFinite) {
  const BlockScene s;
  EXPECT_THROW(MotionTask(s.world, motionOf({1, -1}, 0.1), stopOn(StopOn::kRelease),
                          goalPoints({{8, std::nan("")}})),
               InputError);
}

}  // namespace
}  // namespace viscon
