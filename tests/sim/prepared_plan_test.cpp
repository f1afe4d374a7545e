#include "viscon/sim/prepared_plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "viscon/common/error.h"
#include "sim_data.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

using sim_test::simPlan;
using sim_test::simScene;

std::string errorOf(const Scene& scene, const Plan& plan, double inflate = 1.0) {
  try {
    PreparedPlan p(scene, plan, inflate);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

// Brute force: the distance from p to the closed segment ab, by sampling it finely and
// refining around the nearest sample (an oracle independent of geometry/segment_distance).
double sampledDistance(const Vec2& p, const Segment& s) {
  constexpr int kSamples = 20000;
  double best = 1e300;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = double(i) / kSamples;
    best = std::min(best, (s.a + t * (s.b - s.a) - p).norm());
  }
  return best;
}

TEST(PreparedPlan, StepsAreClassifiedAndDescribedAsThePlanLists) {
  // fig3's vision plan (tests/sim/data/README.md): cross S_A, Type II along A away from the
  // camera until contact, move until stick.
  const PreparedPlan p(simScene("fig3"), simPlan("fig3_vision"));
  ASSERT_EQ(p.steps().size(), 3u);
  EXPECT_EQ(p.steps()[0].kind, StepKind::kCrossing);
  EXPECT_EQ(p.steps()[1].kind, StepKind::kAlong);
  EXPECT_EQ(p.steps()[2].kind, StepKind::kStick);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(p.steps()[static_cast<std::size_t>(k)].number, k + 1);
  EXPECT_EQ(p.steps()[0].name,
            "step 1 (move v* = (-0.8819212643, -0.4713967368), until crossing visual surface A)");
  EXPECT_EQ(p.steps()[1].name,
            "step 2 (Type II along surface A away from the camera, until first contact)");
  EXPECT_EQ(p.steps()[2].name,
            "step 3 (move v* = (0.1737466576, -0.9847903833), until sticking)");
  EXPECT_EQ(p.problem().surfaces[static_cast<std::size_t>(p.steps()[0].feature)].name, "A");
  EXPECT_EQ(p.steps()[1].feature, p.steps()[0].feature);
  EXPECT_FALSE(p.steps()[1].toward_camera);
  EXPECT_GT(p.steps()[0].band, 0.0);
  EXPECT_EQ(p.steps()[2].termination.on, StopOn::kStick);
  EXPECT_TRUE(usesImages(p.steps()[0].kind));
  EXPECT_TRUE(usesImages(p.steps()[1].kind));
  EXPECT_FALSE(usesImages(p.steps()[2].kind));
}

TEST(PreparedPlan, ErrorBoundsAreTheScenesTimesTheInflation) {
  // fig3.yaml: start radius 0.1, cone 10°, ε 0.1, δ 5°, visual_px 1.
  const PreparedPlan p(simScene("fig3"), simPlan("fig3_vision"), 2.5);
  const TrialErrorBounds& e = p.errors();
  EXPECT_DOUBLE_EQ(e.inflate, 2.5);
  EXPECT_NEAR(e.start_radius, 0.25, 1e-15);
  EXPECT_NEAR(e.cone_half_angle, 25.0 * kDeg, 1e-12);
  EXPECT_NEAR(e.position, 0.25, 1e-15);
  EXPECT_NEAR(e.normal, 12.5 * kDeg, 1e-12);
  EXPECT_NEAR(e.visual_px, 2.5, 1e-15);
  EXPECT_NEAR(p.startRadius(), 0.25, 1e-15);
  EXPECT_EQ(p.startCentre(), Vec2(0.7, 1.2));
  for (const PreparedStep& s : p.steps()) EXPECT_NEAR(s.motion.cone_half_angle, 25.0 * kDeg, 1e-12);
}

TEST(PreparedPlan, ContactTerminalSetIsTheExpectedSegmentsWithinTheTolerance) {
  const Scene scene = simScene("fig3");
  const Plan plan = simPlan("fig3_vision");
  const PreparedPlan p(scene, plan);
  const Segment s = plan.steps[2].expected_segments.front();
  const Vec2 t = (s.b - s.a).normalized(), n(-t.y(), t.x());
  const Vec2 mid = 0.5 * (s.a + s.b);
  const double tol = p.tolerance();
  EXPECT_NEAR(tol, 1e-7 * p.diagonal(), 1e-20);
  EXPECT_TRUE(p.inTerminalSet(2, mid));
  EXPECT_TRUE(p.inTerminalSet(2, mid + 0.5 * tol * n));
  EXPECT_FALSE(p.inTerminalSet(2, mid + 3.0 * tol * n));
  EXPECT_TRUE(p.inTerminalSet(2, mid + 3.0 * tol * n, 3.0 * tol));
  EXPECT_FALSE(p.inTerminalSet(2, s.b + 3.0 * tol * t));
  // The distance reported is the distance to the segment (brute-force oracle).
  for (const Vec2& x : {Vec2(mid + 0.01 * n), Vec2(s.b + Vec2(0.03, -0.02)), Vec2(0.3, 0.9)})
    EXPECT_NEAR(p.distanceToTerminalSet(2, x), sampledDistance(x, s), 1e-4 * p.diagonal());
}

TEST(PreparedPlan, CrossingTerminalSetIsTheThickenedSegmentOrTheNextPreimage) {
  const Plan plan = simPlan("fig3_vision");
  const PreparedPlan p(simScene("fig3"), plan);
  const Segment s = plan.steps[0].expected_segments.front();
  const double w = p.steps()[0].band;
  const Vec2 t = (s.b - s.a).normalized(), n(-t.y(), t.x());
  const Vec2 mid = 0.5 * (s.a + s.b);
  // Within 2 w across and past the ends along the segment: in; 2.1 w across: out.
  EXPECT_TRUE(p.inTerminalSet(0, mid + 1.9 * w * n));
  EXPECT_FALSE(p.inTerminalSet(0, mid + 2.1 * w * n));
  EXPECT_TRUE(p.inTerminalSet(0, s.a - 1.9 * w * t));
  EXPECT_FALSE(p.inTerminalSet(0, s.a - 2.1 * w * t));
}

TEST(PreparedPlan, GoalIsTheScenesGoal) {
  // fig3's goal: the edge from (-0.05, 0.2) to (0.05, 0.2).
  const PreparedPlan p(simScene("fig3"), simPlan("fig3_vision"));
  EXPECT_TRUE(p.inGoal(Vec2(0.0, 0.2)));
  EXPECT_TRUE(p.inGoal(Vec2(0.05, 0.2)));
  EXPECT_FALSE(p.inGoal(Vec2(0.0, 0.2 + 1e-3)));
  EXPECT_TRUE(p.inGoal(Vec2(0.0, 0.2 + 1e-3), 1.1e-3));
  EXPECT_FALSE(p.inGoal(Vec2(0.06, 0.2)));
}

TEST(PreparedPlan, RejectsWhatCannotRun) {
  const Scene scene = simScene("fig3");
  const Plan plan = simPlan("fig3_vision");
  EXPECT_THAT(errorOf(simScene("wide_hole"), plan), HasSubstr("not for scene 'wide_hole'"));
  EXPECT_THAT(errorOf(scene, plan, 0.0), HasSubstr("inflate must be finite and > 0"));
  EXPECT_THAT(errorOf(scene, plan, 9.5), HasSubstr("is not below 90 degrees"));
  Plan p = plan;
  p.steps[1].surface = "Z";
  EXPECT_THAT(errorOf(scene, p), HasSubstr("plan step 2: unknown surface 'Z'"));
  p = plan;
  p.sensing = {Sensing::kForce};
  EXPECT_THAT(errorOf(scene, p), HasSubstr("plan step 1: uses vision sensing"));
  p = plan;
  p.steps[2].expected_segments.clear();
  EXPECT_THAT(errorOf(scene, p), HasSubstr("plan step 3: no expected set"));
  p = plan;
  p.steps[1].stop = StopOn::kStick;
  EXPECT_THAT(errorOf(scene, p), HasSubstr("plan step 2: a Type II motion"));
}

TEST(PreparedPlan, DescribesEveryActionAndTermination) {
  PlanStep s;
  s.velocity = Vec2(0, -1);
  s.stop = StopOn::kContact;
  EXPECT_EQ(describeAction(s), "move v* = (0, -1)");
  EXPECT_EQ(describeTermination(s), "first contact");
  s.stop_normal = Vec2(0, 1);
  EXPECT_EQ(describeTermination(s), "contact with sensed normal (0, 1)");
  s.stop = StopOn::kRelease;
  EXPECT_EQ(describeTermination(s), "contact is lost");
  s.stop = StopOn::kRegion;
  EXPECT_EQ(describeTermination(s), "sensed position in a region");
  s.action = PlanStep::Action::kAlongSurface;
  s.surface = "B";
  s.toward_camera = true;
  EXPECT_EQ(describeAction(s), "Type II along surface B toward the camera");
  s.action = PlanStep::Action::kVisualCompliant;
  EXPECT_THAT(describeAction(s), HasSubstr("goal-driven vision + force"));
}

}  // namespace
}  // namespace viscon
