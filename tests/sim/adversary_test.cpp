#include "viscon/sim/adversary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/sim_scenes.h"
#include "viscon/common/error.h"

namespace viscon {
namespace {

using namespace sim_test;

// Block [2, 8] × [0, 3]; the goal is the middle of its top, x ∈ [3, 7].
struct TopGoal {
  CSpace cs = pointSpace(Box({0, 0}, {10, 10}), {Polygon::rectangle(Box({2, 1}, {8, 3}))});
  ModelWorld world{cs};
  MotionModel motion = motionOf({0, -1}, 0.3);
  Termination term = stopOn(StopOn::kContact);
  Goal goal = goalSegments({{{3, 3}, {7, 3}}});
};

TEST(Adversary, FindsTheExtremeRayThatMissesTheGoal) {
  const TopGoal s;
  const MotionTask task(s.world, s.motion, s.term, s.goal);
  // From (3.2, 6) the centre ray lands at x = 3.2 (goal), the right extreme R(−θ) v̂* at
  // x = 3.2 − 3 tan θ ≈ 2.27 (outside the goal, still on the block).
  const Vec2 start(3.2, 6);
  ConstantPolicy centre(0.0), left(1.0);
  ASSERT_TRUE(task.run(start, centre).success());
  ASSERT_TRUE(task.run(start, left).success());
  const auto failure = findFailure(task, start);
  ASSERT_TRUE(failure.has_value());
  EXPECT_EQ(failure->outcome.status, RunStatus::kOutsideGoal);
  EXPECT_NEAR(failure->outcome.point.x(), 3.2 - 3 * std::tan(0.3), 1e-12);
  EXPECT_EQ(failure->policy->describe(), "constant s=-1");
  EXPECT_EQ(failure->runs, 1u);
  // The kept policy replays the failure.
  const Outcome again = task.run(start, *failure->policy);
  EXPECT_EQ(again.point, failure->outcome.point);
  EXPECT_EQ(again.status, failure->outcome.status);
}

TEST(Adversary, FindsNothingWellInsideTheStrongBackprojection) {
  const TopGoal s;
  // From (5, 4) every cone ray lands within tan(0.3) ≈ 0.31 of x = 5.
  AdversaryOptions options;
  EXPECT_FALSE(findFailure(s.world, {5, 4}, s.motion, s.term, s.goal, options).has_value());
}

// An incline at 21° (rising to the right) with friction φ = 1.5°: sticking needs a
// direction within 1.5° of −n, i.e. 19.5°…22.5° from v* = (0, −1). Every other direction
// slides off either end and drops onto the watched goal line y = 0.5. Constant directions of
// the battery (0°, ±6°, ±18°, ±30° for θ = 30°) and switches between the extremes never
// stick, so only the reactive search's push-into-the-edge choice finds the failure.
struct Incline {
  static constexpr double kAngle = 21 * kDeg;
  CSpace cs = pointSpace(Box({0, 0}, {10, 10}),
                         {Polygon({{2, 1},
                                   {2 + 6 * std::cos(kAngle), 1},
                                   {2 + 6 * std::cos(kAngle), 1 + 6 * std::sin(kAngle)}})});
  ModelWorld world{cs};
  Termination term = stopOn(StopOn::kCrossing);
  Goal goal = goalSegments({{{0.5, 0.5}, {9.5, 0.5}}});
};

TEST(Adversary, ReactiveSearchFindsTheStickingDirectionOnAnIncline) {
  const Incline s;
  const MotionModel m = motionOf({0, -1}, 30 * kDeg, std::tan(1.5 * kDeg));
  const MotionTask task(s.world, m, s.term, s.goal);
  const Vec2 start(5, 6);
  for (const double c : {-1.0, -0.6, -0.2, 0.0, 0.2, 0.6, 1.0}) {
    ConstantPolicy constant(c);
    EXPECT_TRUE(task.run(start, constant).success()) << c;
  }
  const auto failure = findFailure(task, start);
  ASSERT_TRUE(failure.has_value());
  EXPECT_EQ(failure->outcome.status, RunStatus::kStuck) << failure->briefReport();
  EXPECT_EQ(failure->policy->describe().rfind("reactive tree", 0), 0u) << failure->briefReport();
  // The stuck point is on the incline.
  const Vec2 p = failure->outcome.point;
  EXPECT_NEAR(p.y() - 1 - (p.x() - 2) * std::tan(Incline::kAngle), 0.0, 1e-9);
  const Outcome again = task.run(start, *failure->policy);
  EXPECT_EQ(again.status, RunStatus::kStuck);
  EXPECT_EQ(again.point, p);
}

TEST(Adversary, NoFailureWhenNoDirectionCanStick) {
  const Incline s;
  // θ = 15°: the cone stays ≥ 6° away from −n, outside the friction cone; everything slides
  // down to the left and drops onto the goal line.
  const MotionModel m = motionOf({0, -1}, 15 * kDeg, std::tan(1.5 * kDeg));
  const auto failure = findFailure(s.world, {5, 6}, m, s.term, s.goal);
  EXPECT_FALSE(failure.has_value()) << failure->briefReport();
}

TEST(Adversary, StopsAtTheRunBudgetAndValidatesOptions) {
  const TopGoal s;
  AdversaryOptions options;
  options.max_runs = 5;
  const MotionTask task(s.world, s.motion, s.term, s.goal);
  EXPECT_FALSE(findFailure(task, {5, 4}, options).has_value());
  options.tree_depth = -1;
  std::string why;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_NE(why.find("tree_depth"), std::string::npos);
  EXPECT_THROW(findFailure(task, {5, 4}, options), InputError);
}

TEST(Adversary, AnInvalidStartFailsAtOnce) {
  const TopGoal s;
  const auto failure = findFailure(s.world, {5, 2}, s.motion, s.term, s.goal);
  ASSERT_TRUE(failure.has_value());
  EXPECT_EQ(failure->outcome.status, RunStatus::kInvalidStart);
}

}  // namespace
}  // namespace viscon
