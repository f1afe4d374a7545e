#include "viscon/sim/executor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "viscon/camera/camera2d.h"
#include "viscon/common/error.h"
#include "sim_data.h"

namespace viscon {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

using sim_test::simPlan;
using sim_test::simScene;
Scene fig3() {
  return simScene("fig3");
}

std::string errorOf(const Scene& scene, const Plan& plan, const ExecutorOptions& o = {}) {
  try {
    Executor e(scene, plan, o);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

// A floor, and a ramp (normal 45° off vertical) hanging above it: a point dropped on the
// ramp slides off its lower corner and falls onto the floor.
const char* kRampScene = R"(
version: 1
name: ramp
world:
  bounds: [-1.0, -0.2, 1.0, 1.5]
  obstacles:
    - {name: floor, polygon: [[-1.0, -0.2], [1.0, -0.2], [1.0, 0.0], [-1.0, 0.0]]}
    - {name: ramp, polygon: [[-0.3, 0.3], [0.0, 0.3], [-0.3, 0.6]]}
robot:
  point: [0.0, 0.0]
uncertainty:
  start: {center: [-0.15, 1.0], radius: 0.05}
  control_cone_deg: 2
  position_sensing: 0.05
  force_normal_deg: 5
  friction: 0.0
goal:
  edge: {from: [-0.9, 0.0], to: [0.9, 0.0]}
planner:
  sensing: [force, position]
)";

// Move down until the sensed position is in Q = P ⊖ ε, P = [-0.5, 0.5] x [0.1, 0.6].
const char* kRegionScene = R"(
version: 1
name: region
world:
  bounds: [-1.0, -0.2, 1.0, 1.5]
  obstacles:
    - {name: floor, polygon: [[-1.0, -0.2], [1.0, -0.2], [1.0, 0.0], [-1.0, 0.0]]}
robot:
  point: [0.0, 0.0]
uncertainty:
  start: {center: [0.0, 1.0], radius: 0.05}
  control_cone_deg: 5
  position_sensing: 0.05
  force_normal_deg: 5
  friction: 0.0
goal:
  region: [[-0.5, 0.1], [0.5, 0.1], [0.5, 0.6], [-0.5, 0.6]]
planner:
  sensing: [force, position]
)";

Plan oneStep(const std::string& scene, const PlanStep& step, std::vector<Sensing> sensing) {
  Plan p;
  p.status = PlanStatus::kFound;
  p.scene = scene;
  p.sensing = std::move(sensing);
  p.steps = {step};
  return p;
}

Plan rampPlan() {
  PlanStep s;
  s.velocity = Vec2(0, -1);
  s.stop = StopOn::kContact;
  s.stop_normal = Vec2(0, 1);
  s.stop_normal_cone = 5.0 * kDeg + 1e-6;
  s.expected_segments = {{{-0.9, 0.0}, {0.9, 0.0}}};
  return oneStep("ramp", s, {Sensing::kForce});
}

Plan regionPlan() {
  PlanStep s;
  s.velocity = Vec2(0, -1);
  s.stop = StopOn::kRegion;
  s.stop_region = PolygonSet(Polygon::rectangle(Box({-0.45, 0.15}, {0.45, 0.55})));
  s.expected_region = PolygonSet(Polygon::rectangle(Box({-0.4, 0.2}, {0.4, 0.5})));
  return oneStep("region", s, {Sensing::kForce, Sensing::kPosition});
}

TEST(Executor, RejectsAPlanForAnotherScene) {
  const Scene wide = simScene("wide_hole");
  EXPECT_THAT(errorOf(wide, simPlan("fig3_vision")),
              HasSubstr("the plan is for scene 'fig3', not for scene 'wide_hole'"));
}

TEST(Executor, RejectsAnUnknownSurface) {
  Plan p = simPlan("fig3_vision");
  p.steps[0].stop_surface = "Z";
  EXPECT_THAT(errorOf(fig3(), p),
              HasSubstr("plan step 1: unknown surface 'Z'; the scene's features are A"));
  p = simPlan("fig3_vision");
  p.steps[1].surface = "C";
  EXPECT_THAT(errorOf(fig3(), p), HasSubstr("plan step 2: unknown surface 'C'"));
}

TEST(Executor, RejectsPlansWithNothingToExecute) {
  Plan p = simPlan("fig3_vision");
  p.status = PlanStatus::kStepLimit;
  EXPECT_THAT(errorOf(fig3(), p), HasSubstr("status is 'step_limit', not 'found'"));
  p.status = PlanStatus::kFound;
  p.steps.clear();
  EXPECT_THAT(errorOf(fig3(), p), HasSubstr("the plan has no steps"));
  p = simPlan("fig3_vision");
  p.steps[2].expected_segments.clear();
  EXPECT_THAT(errorOf(fig3(), p), HasSubstr("plan step 3: no expected set"));
  p = simPlan("fig3_vision");
  p.steps[2].action = PlanStep::Action::kVisualCompliant;
  p.steps[2].expected_segments = {{{0.9, 1.4}, {0.95, 1.45}}};  // behind the camera's view
  EXPECT_THAT(errorOf(fig3(), p), HasSubstr("plan step 3: the goal"));
  EXPECT_THAT(errorOf(fig3(), p), HasSubstr("is not in the camera's view"));
}

TEST(Executor, RejectsSensingThePlanDoesNotList) {
  Plan p = simPlan("fig3_vision");
  p.sensing = {Sensing::kForce, Sensing::kPosition};
  EXPECT_THAT(errorOf(fig3(), p), HasSubstr("plan step 1: uses vision sensing"));
}

TEST(Executor, RejectsAnInflatedConePast90Degrees) {
  ExecutorOptions o;
  o.inflate = 9.0;  // 10° × 9 = 90°
  EXPECT_THAT(errorOf(fig3(), simPlan("fig3_vision"), o), HasSubstr("not below 90 degrees"));
  o.inflate = 0.0;
  EXPECT_THAT(errorOf(fig3(), simPlan("fig3_vision"), o),
              HasSubstr("inflate must be finite and > 0"));
}

TEST(Executor, TrialsAreDeterministicAndIndependent) {
  const Executor e(fig3(), simPlan("fig3_vision"));
  for (std::uint64_t i = 0; i < 50; ++i) {
    const TrialResult a = e.runTrial(7, i, true), b = e.runTrial(7, i, true);
    EXPECT_EQ(a.success, b.success);
    EXPECT_EQ(a.point, b.point);
    EXPECT_EQ(a.path, b.path);
    // Recording does not change the trial.
    EXPECT_EQ(e.runTrial(7, i).point, a.point);
  }
  EXPECT_NE(e.runTrial(7, 0, true).path.front(), e.runTrial(7, 1, true).path.front());
  EXPECT_NE(e.runTrial(7, 0, true).path.front(), e.runTrial(8, 0, true).path.front());
  EXPECT_NE(Executor::trialSeed(1, 2), Executor::trialSeed(2, 1));
}

TEST(Executor, StartsAreDrawnInTheInflatedStartBall) {
  const Scene scene = fig3();
  for (const double k : {1.0, 2.0}) {
    ExecutorOptions o;
    o.inflate = k;
    const Executor e(scene, simPlan("fig3_vision"), o);
    const double r = k * scene.uncertainty.start_radius;
    double largest = 0.0;
    for (std::uint64_t i = 0; i < 500; ++i) {
      const TrialResult t = e.runTrial(3, i, true);
      const double d = (t.path.front() - scene.uncertainty.start_center).norm();
      EXPECT_LE(d, r * (1 + 1e-12));
      largest = std::max(largest, d);
    }
    EXPECT_GT(largest, 0.999 * r);  // the rim is drawn
  }
}

// The visual predicate fires where the sensed image of P̂ crosses the feature's image, the
// image measured with an error of at most K visual_px pixels: every firing point's true
// image lies within K px of the feature's (measured here with the camera model directly).
TEST(Executor, VisualCrossingFiresInsideTheResolutionBand) {
  const Scene scene = fig3();
  const SceneCamera& c = *scene.camera;
  const Camera2D camera = Camera2D::fromCentre(c.center, c.look, c.focal_length,
                                               LineSensor::fromSize(c.width, c.pixels));
  const double feature = camera.project(scene.feature("A")->point).image.xi;
  const double pixel = camera.sensor().pixel_width;
  for (const double k : {1.0, 2.0}) {
    ExecutorOptions o;
    o.inflate = k;
    const Executor e(scene, simPlan("fig3_vision"), o);
    double lo = 0.0, hi = 0.0;
    int fired = 0;
    for (std::uint64_t i = 0; i < 1000; ++i) {
      const TrialResult t = e.runTrial(11, i, true);
      if (!t.success && t.step == 1) continue;  // never crossed (inflated start or cone)
      ASSERT_GE(t.step_ends.size(), 1u);
      const double offset = (camera.project(t.step_ends[0]).image.xi - feature) / pixel;
      EXPECT_LE(std::abs(offset), k * scene.uncertainty.visual_px * (1 + 1e-9)) << "trial " << i;
      lo = std::min(lo, offset);
      hi = std::max(hi, offset);
      ++fired;
    }
    EXPECT_GT(fired, 500);
    // Localised across the whole band, not at its far edge only.
    EXPECT_LT(lo, -0.95 * k);
    EXPECT_GT(hi, 0.95 * k);
  }
}

// A contact ends the motion only when its sensed normal is in the condition's cone: the
// ramp (45° off) never does at K = 1, and the point slides off it onto the floor.
TEST(Executor, ContactNormalConditionIgnoresOtherEdges) {
  const Scene scene = parseScene(kRampScene, "ramp.yaml").scene;
  const Executor e(scene, rampPlan());
  int via_ramp = 0;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const TrialResult t = e.runTrial(5, i, true);
    ASSERT_TRUE(t.success) << t.detail;
    EXPECT_NEAR(t.point.y(), 0.0, 1e-12);
    for (const Vec2& p : t.path) via_ramp += std::abs(p.x() + p.y() - 0.3) < 1e-9 && p.x() > -0.3;
  }
  EXPECT_GT(via_ramp, 1000);  // most land on the ramp first
  // With the sensing error inflated to 9 × 5° = 45°, the ramp's sensed normal can be within
  // the cone: those contacts end on the ramp, outside the expected set, and are reported.
  ExecutorOptions o;
  o.inflate = 9.0;
  const Executor stressed(scene, rampPlan(), o);
  int on_ramp = 0;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const TrialResult t = stressed.runTrial(5, i);
    if (t.success || t.reason != FailureReason::kOutsideExpected) continue;
    EXPECT_EQ(t.step, 1);
    EXPECT_THAT(t.detail, HasSubstr("from its expected set"));
    on_ramp += std::abs(t.point.x() + t.point.y() - 0.3) < 1e-9;
  }
  EXPECT_GT(on_ramp, 0);
}

// Sensed position = true + e, |e| ≤ ε: "sensed ∈ Q" fires once the true position is in
// Q − e, so moving down the point stops with y in [Q.top − ε, Q.top + ε].
TEST(Executor, PositionPredicateFiresWithinEpsilon) {
  const Scene scene = parseScene(kRegionScene, "region.yaml").scene;
  const Executor e(scene, regionPlan());
  double lo = 1.0, hi = 0.0;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const TrialResult t = e.runTrial(9, i);
    ASSERT_TRUE(t.success) << t.detail;
    EXPECT_GE(t.point.y(), 0.55 - 0.05 - 1e-9);
    EXPECT_LE(t.point.y(), 0.55 + 0.05 + 1e-9);
    EXPECT_LE((t.sensed - t.point).norm(), 0.05 * (1 + 1e-12));
    lo = std::min(lo, t.point.y());
    hi = std::max(hi, t.point.y());
  }
  EXPECT_LT(lo, 0.505);
  EXPECT_GT(hi, 0.595);
  // Three times the error: some stop above P (more than ε from Q), and are reported.
  ExecutorOptions o;
  o.inflate = 3.0;
  const Executor stressed(scene, regionPlan(), o);
  int outside = 0;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const TrialResult t = stressed.runTrial(9, i);
    if (!t.success) {
      EXPECT_EQ(t.reason, FailureReason::kOutsideExpected) << t.detail;
      EXPECT_GT(t.point.y(), 0.6);
      ++outside;
    }
  }
  EXPECT_GT(outside, 0);
}

// Goal-driven vision + force (paper §5, fig4): from a contact on the pocket's floor or on
// the left block's wall, the servo slides along the contact, across the concave corner,
// and stops where P̂'s image is the goal's within K visual_px pixels.
TEST(Executor, VisionForceConvergesOnTheGoalsImage) {
  const Scene scene = simScene("fig4");
  const SceneCamera& c = *scene.camera;
  const Camera2D camera = Camera2D::fromCentre(c.center, c.look, c.focal_length,
                                               LineSensor::fromSize(c.width, c.pixels));
  const double goal = camera.project(Vec2(0.0, 0.0)).image.xi;
  const double pixel = camera.sensor().pixel_width;
  for (const double k : {1.0, 2.0}) {
    ExecutorOptions o;
    o.inflate = k;
    const Executor e(scene, simPlan("fig4_vision"), o);
    int from_wall = 0, succeeded = 0;
    for (std::uint64_t i = 0; i < 2000; ++i) {
      const TrialResult t = e.runTrial(13, i, true);
      if (k == 1.0) {
        ASSERT_TRUE(t.success) << t.detail;
      }
      if (!t.success) continue;
      ++succeeded;
      ASSERT_EQ(t.step_ends.size(), 2u);
      EXPECT_NEAR(t.point.y(), 0.0, 1e-12);
      EXPECT_LE(std::abs(camera.project(t.point).image.xi - goal) / pixel, k * (1 + 1e-9));
      if (std::abs(t.step_ends[0].x() + 0.3) < 1e-12 && t.step_ends[0].y() > 1e-9) {
        ++from_wall;
        // It went down the wall into the corner, then along the floor.
        EXPECT_NE(std::find(t.path.begin(), t.path.end(), Vec2(-0.3, 0.0)), t.path.end());
      }
    }
    EXPECT_GT(succeeded, 1000);
    if (k == 2.0) {
      EXPECT_GT(from_wall, 0);
    }
  }
}

// The release predicate (tests/sim/data/ledge_release.json): every direction of the cone
// lands on the ledge's top, slides to its convex corner (0.2, 0.6) and loses the contact
// exactly there; the drops that follow (to a sensed height, then to the floor) start from
// that contact and land on the floor below the corner.
TEST(Executor, ReleaseEndsAtTheLedgesCorner) {
  const Scene scene = simScene("ledge");
  const Executor e(scene, simPlan("ledge_release"));
  const double theta = scene.uncertainty.control_cone_deg * kDeg;
  int down_the_side = 0, away_from_it = 0;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const TrialResult t = e.runTrial(21, i, true);
    ASSERT_TRUE(t.success) << t.detail;
    ASSERT_EQ(t.step_ends.size(), 3u);
    EXPECT_EQ(t.step_ends[0], Vec2(0.2, 0.6));
    EXPECT_NEAR(t.step_ends[1].y(), 0.3, 1e-12);
    // Leaning left it slides down the ledge's side and falls 0.4 from (0.2, 0.4); leaning
    // right it falls 0.6 from the corner.
    EXPECT_NEAR(t.point.y(), 0.0, 1e-12);
    EXPECT_GE(t.point.x(), 0.2 - 0.4 * std::tan(theta) - 1e-12);
    EXPECT_LE(t.point.x(), 0.2 + 0.6 * std::tan(theta) + 1e-12);
    const bool side = std::find(t.path.begin(), t.path.end(), Vec2(0.2, 0.4)) != t.path.end();
    down_the_side += side;
    away_from_it += !side && t.point.x() > 0.2;
  }
  EXPECT_GT(down_the_side, 100);
  EXPECT_GT(away_from_it, 100);
}

TEST(Executor, ReleaseFailuresAreReported) {
  const Scene scene = simScene("ledge");
  // K = 3: a start ball of radius 0.15 and a cone of 15° miss the ledge from some starts;
  // those fly into the bounds, or land on the floor, lose no contact and slide into the
  // bounds at (1, 0). The drops from the corner land in x ∈ [0.2 − 0.4 tan 15°, 0.2 + 0.6
  // tan 15°], partly outside the last step's expected [0.1, 0.3].
  ExecutorOptions o;
  o.inflate = 3.0;
  const Executor stressed(scene, simPlan("ledge_release"), o);
  int slid_into_bounds = 0, bounds = 0, missed = 0;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const TrialResult t = stressed.runTrial(22, i);
    if (t.success) continue;
    if (t.step == 1) {
      EXPECT_EQ(t.reason, FailureReason::kBounds) << t.detail;
      EXPECT_THAT(t.detail, HasSubstr("step 1 (move v* = (0.7071067812, -0.7071067812), until "
                                      "contact is lost) touched the workspace bounds"));
      slid_into_bounds += t.point == Vec2(1.0, 0.0);
      ++bounds;
    } else {
      EXPECT_EQ(t.step, 3);
      EXPECT_EQ(t.reason, FailureReason::kOutsideExpected) << t.detail;
      EXPECT_NEAR(t.point.y(), 0.0, 1e-12);
      EXPECT_TRUE(t.point.x() < 0.1 || t.point.x() > 0.3) << t.detail;
      ++missed;
    }
  }
  EXPECT_GT(bounds, 0);
  EXPECT_GT(slid_into_bounds, 0);
  EXPECT_GT(missed, 0);
  // An expected region that misses the corner: every trial ends outside it, 0.01 away.
  Plan shifted = simPlan("ledge_release");
  shifted.steps[0].expected_region = PolygonSet(Polygon::rectangle(Box({0.21, 0.58}, {0.22, 0.6})));
  const Executor elsewhere(scene, shifted);
  for (std::uint64_t i = 0; i < 100; ++i) {
    const TrialResult t = elsewhere.runTrial(23, i);
    ASSERT_FALSE(t.success);
    EXPECT_EQ(t.reason, FailureReason::kOutsideExpected);
    EXPECT_EQ(t.point, Vec2(0.2, 0.6));
    EXPECT_THAT(t.detail, HasSubstr("ended at (0.2, 0.6), 0.01 from its expected set"));
  }
  // Friction μ = 1.5 holds the robot wherever it lands on the ledge (45° ± 5° off the
  // normal, inside the 56° friction cone): the motion never loses the contact, a failure.
  Scene sticky = scene;
  sticky.uncertainty.friction = 1.5;
  const Executor stuck(sticky, simPlan("ledge_release"));
  for (std::uint64_t i = 0; i < 100; ++i) {
    const TrialResult t = stuck.runTrial(24, i);
    ASSERT_FALSE(t.success);
    EXPECT_EQ(t.reason, FailureReason::kStuck) << t.detail;
    EXPECT_NEAR(t.point.y(), 0.6, 1e-12);
  }
}

TEST(Executor, RejectsReleaseStepsItCannotCheckOrSense) {
  const Scene scene = simScene("ledge");
  Plan p = simPlan("ledge_release");
  p.steps[0].expected_region = PolygonSet();
  p.steps[0].expected_segments = {{{0.1, 0.6}, {0.2, 0.6}}};
  EXPECT_THAT(errorOf(scene, p), HasSubstr("plan step 1: a release step ends in a region"));
  p = simPlan("ledge_release");
  p.sensing = {Sensing::kPosition};
  EXPECT_THAT(errorOf(scene, p), HasSubstr("plan step 1: uses force sensing"));
}

TEST(Executor, FailureReasonsHaveStableCodes) {
  EXPECT_EQ(toString(FailureReason::kStartNotFree), "start_not_free");
  EXPECT_EQ(toString(FailureReason::kOutsideExpected), "outside_expected");
  EXPECT_EQ(toString(FailureReason::kBounds), "bounds");
  EXPECT_EQ(toString(FailureReason::kStuck), "stuck");
  EXPECT_EQ(toString(FailureReason::kBudget), "budget");
  EXPECT_EQ(toString(FailureReason::kMissedGoal), "missed_goal");
  EXPECT_EQ(toString(FailureReason::kLostContact), "lost_contact");
  EXPECT_EQ(toString(FailureReason::kOutOfView), "out_of_view");
}

}  // namespace
}  // namespace viscon
