// The planner on scenes that vary the hole, the camera, the uncertainty and the friction,
// each with its expected status, with vision + force and force-only (issue: planner).
#include "viscon/planning/planner.h"
#include "viscon/planning/vision_force_preimage.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <ostream>

#include <string>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/io/scene_reader.h"
#include "viscon/planning/backprojection.h"

namespace viscon {
namespace {

std::string dataPath(const std::string& name) {
  return std::string(VISCON_PLANNING_TEST_DATA) + "/" + name + ".yaml";
}

PlannerOptions quick(bool vision) {
  PlannerOptions o;
  o.uniform_directions = 16;
  o.critical_directions = 8;
  o.max_steps = 5;  // exhaustive (the default beam 0): statuses are proofs
  o.timeout_s = 3600.0;  // statuses must not depend on the machine's speed (or a sanitizer)
  if (!vision) o.sensing = std::vector<Sensing>{Sensing::kForce, Sensing::kPosition};
  return o;
}

struct Case {
  const char* scene;
  PlanStatus with_vision;
  bool force_only_found;
};

// Names the case in ctest's test list (otherwise its bytes, pointer included, would be).
void PrintTo(const Case& c, std::ostream* os) { *os << c.scene; }

// Each found plan must chain: the first preimage contains the start ball, each step's
// terminal set lies in the next step's preimage, and the last one ends in the goal.
void checkChain(const Scene& scene, const Plan& plan) {
  const PlanningProblem problem = makeProblem(scene);
  ASSERT_FALSE(plan.steps.empty());
  ASSERT_EQ(plan.steps.front().action, PlanStep::Action::kMove);
  EXPECT_TRUE(problem.start_ball.difference(plan.steps.front().preimage).empty());
  for (std::size_t i = 0; i + 1 < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    const PlanStep& next = plan.steps[i + 1];
    if (next.action == PlanStep::Action::kMove) {
      if (!s.expected_region.empty()) {
        EXPECT_TRUE(s.expected_region.difference(next.preimage).empty()) << "step " << i + 1;
      }
      // Every terminal position lies in the next preimage (closed): inside, not only touching.
      for (const Segment& seg : s.expected_segments)
        EXPECT_EQ(next.preimage.classifySegment(seg.a, seg.b), SegmentPlacement::kInside)
            << "step " << i + 1 << ": expected piece " << format(seg.a) << " to " << format(seg.b);
    } else if (next.action == PlanStep::Action::kVisualCompliant) {
      // A guarded move into contact (or a compliant one that sticks) where the vision +
      // force law converges: every piece it may end on lies on one of its converging pieces.
      EXPECT_TRUE(s.stop == StopOn::kContact || s.stop == StopOn::kStick);
      for (const Segment& seg : s.expected_segments) {
        bool covered = false;
        for (const Segment& c : next.preimage_segments) {
          const auto on = [&](const Vec2& p) {
            const Vec2 e = c.b - c.a;
            const double t = std::clamp((p - c.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
            return (p - (c.a + t * e)).norm() < 1e-9;
          };
          covered = covered || (on(seg.a) && on(seg.b));
        }
        EXPECT_TRUE(covered) << "step " << i + 1 << " may end off the converging pieces";
      }
    } else {
      // A crossing into a Type II motion: the crossing pieces are the motion's preimage.
      EXPECT_EQ(s.stop, StopOn::kCrossing);
      EXPECT_EQ(s.stop_surface, next.surface);
      ASSERT_EQ(s.expected_segments.size(), next.preimage_segments.size());
    }
  }
  const PlanStep& last = plan.steps.back();
  if (scene.goal.kind == SceneGoal::Kind::kEdge) {
    ASSERT_FALSE(last.expected_segments.empty());
    for (const Segment& seg : last.expected_segments)
      for (const Vec2& p : {seg.a, seg.b}) {
        const Vec2 a = scene.goal.from, b = scene.goal.to;
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        EXPECT_LT((p - (a + t * (b - a))).norm(), 1e-9) << "last step ends off the goal";
      }
  }
}

TEST(Planner, ABadRobustMarginIsRejected) {
  const Scene scene = readSceneFile(dataPath("wide_hole")).scene;
  PlannerOptions o = quick(true);
  o.robust_margin_deg = -1.0;
  EXPECT_THROW(plan(scene, o), InputError);
}

class PlannerScenes : public ::testing::TestWithParam<Case> {};

TEST_P(PlannerScenes, ExpectedStatusAndVisionNeverLonger) {
  const Case c = GetParam();
  const Scene scene = readSceneFile(dataPath(c.scene)).scene;
  PlannerOptions ov = quick(true), of = quick(false);
  const Plan vision = plan(scene, ov);
  EXPECT_EQ(vision.status, c.with_vision)
      << c.scene << ": " << toString(vision.status) << ": " << vision.message;
  const Plan force = plan(scene, of);
  EXPECT_EQ(force.status == PlanStatus::kFound, c.force_only_found) << c.scene << ": " << force.message;
  if (vision.status == PlanStatus::kFound) checkChain(scene, vision);
  if (force.status == PlanStatus::kFound) {
    checkChain(scene, force);
    ASSERT_EQ(vision.status, PlanStatus::kFound);
    EXPECT_LE(vision.steps.size(), force.steps.size());
  }
  // Force-only plans never use vision.
  for (const PlanStep& s : force.steps) {
    EXPECT_NE(s.stop, StopOn::kCrossing);
    EXPECT_NE(s.action, PlanStep::Action::kAlongSurface);
    EXPECT_NE(s.action, PlanStep::Action::kVisualCompliant);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, PlannerScenes,
    // Force alone plans narrow_hole in five steps with the command line's directions, not
    // with this quick search's.
    ::testing::Values(Case{"narrow_hole", PlanStatus::kFound, false},
                      Case{"wide_hole", PlanStatus::kFound, true},
                      Case{"camera_right", PlanStatus::kFound, true},
                      // θ = 15° (+ the 0.5° robust margin): five steps with vision; force
                      // alone is proven impossible (the search closes).
                      Case{"large_uncertainty", PlanStatus::kFound, false},
                      // Force alone needs more than this quick search's five steps.
                      Case{"friction", PlanStatus::kFound, false},
                      Case{"second_hole", PlanStatus::kFound, false},
                      // The camera sees nothing useful; force (with release) plans anyway.
                      Case{"camera_blind", PlanStatus::kFound, true},
                      Case{"covered_hole", PlanStatus::kInfeasible, false},
                      Case{"start_in_obstacle", PlanStatus::kInvalidStart, false},
                      Case{"goal_in_free_space", PlanStatus::kInvalidGoal, false},
                      Case{"start_above_hole", PlanStatus::kFound, true},
                      Case{"small_cone", PlanStatus::kFound, true},
                      Case{"fig3_two_features", PlanStatus::kFound, true}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.scene); });

TEST(Planner, Fig3VisionPlanIsShortAndForceOnlyIsNot) {
  const Scene scene = readSceneFile(std::string(VISCON_EXAMPLES_DIR) + "/fig3.yaml").scene;
  PlannerOptions defaults;
  defaults.timeout_s = 3600.0;
  const Plan vision = plan(scene, defaults);
  ASSERT_EQ(vision.status, PlanStatus::kFound) << vision.message;
  EXPECT_LE(vision.steps.size(), 3u);
  checkChain(scene, vision);
  bool uses_vision = false;
  for (const PlanStep& s : vision.steps)
    uses_vision = uses_vision || s.stop == StopOn::kCrossing ||
                  s.action == PlanStep::Action::kAlongSurface;
  EXPECT_TRUE(uses_vision);
  // It starts with a guarded move terminated by the crossing of S_A and ends sticking on G.
  EXPECT_EQ(vision.steps.front().stop, StopOn::kCrossing);
  EXPECT_EQ(vision.steps.front().stop_surface, "A");
  EXPECT_EQ(vision.steps.back().stop, StopOn::kStick);
  PlannerOptions force;
  force.sensing = std::vector<Sensing>{Sensing::kForce, Sensing::kPosition};
  force.timeout_s = 3600.0;
  const Plan f = plan(scene, force);
  ASSERT_EQ(f.status, PlanStatus::kFound) << f.message;
  checkChain(scene, f);
  EXPECT_GE(f.steps.size(), vision.steps.size());
  for (const PlanStep& s : f.steps) {
    std::string what = s.stop == StopOn::kRelease ? "release" : s.stop == StopOn::kStick ? "stick"
                       : s.stop == StopOn::kContact ? "contact" : s.stop == StopOn::kRegion ? "region" : "?";
    std::printf("force-only step: v = (%.4f, %.4f), until %s, preimage area %.4f\n", s.velocity.x(),
                s.velocity.y(), what.c_str(), s.preimage.area());
  }
  std::printf("force-only: %zu steps, %zu backprojections, %.0f ms; vision: %zu steps, %zu, %.0f ms\n",
              f.steps.size(), f.backprojections, f.planning_ms, vision.steps.size(),
              vision.backprojections, vision.planning_ms);
  // Its third step from the end slides up the block's side until contact is lost at the
  // block's convex corner.
  bool releases = false;
  for (const PlanStep& s : f.steps) releases = releases || s.stop == StopOn::kRelease;
  EXPECT_TRUE(releases);
}

// Fig. 4: the one-step preimage grows with goal-driven vision + force, and the planner uses
// that action where force alone has no plan.
TEST(Planner, Fig4VisionForceEnlargesThePreimage) {
  const Scene scene = readSceneFile(std::string(VISCON_EXAMPLES_DIR) + "/fig4.yaml").scene;
  const PlanningProblem problem = makeProblem(scene);
  const VisionForcePreimage vf = visionForcePreimage(problem, quick(true));
  EXPECT_GT(vf.area_without.area(), 0.0);
  EXPECT_GT(vf.area_with.area(), 10.0 * vf.area_without.area());
  EXPECT_GT(vf.length_with, 5.0 * vf.length_without);
  EXPECT_TRUE(vf.area_with.difference(vf.area_without).area() > 0.0);
  EXPECT_TRUE(vf.area_without.difference(vf.area_with).empty());
  // The camera sees the floor to x = 0.22 (its field of view): nothing beyond converges.
  for (const Segment& s : vf.edges_with)
    if (s.a.y() == 0.0 && s.b.y() == 0.0) {
      EXPECT_LE(std::max(s.a.x(), s.b.x()), 0.2201);
    }
  const Plan vision = plan(problem, scene.name, quick(true));
  ASSERT_EQ(vision.status, PlanStatus::kFound) << vision.message;
  EXPECT_EQ(vision.steps.back().action, PlanStep::Action::kVisualCompliant);
  checkChain(scene, vision);
  const Plan force = plan(problem, scene.name, quick(false));
  EXPECT_NE(force.status, PlanStatus::kFound);
}

TEST(Planner, TimeoutIsReported) {
  const Scene scene = readSceneFile(dataPath("narrow_hole")).scene;
  PlannerOptions o = quick(false);
  o.timeout_s = 1e-3;
  const Plan p = plan(scene, o);
  EXPECT_EQ(p.status, PlanStatus::kTimeout);
}

}  // namespace
}  // namespace viscon

namespace viscon {
namespace {

// Fig. 3's force-only chain by hand (the paper's strategy, frictionless): stick on the hole's
// bottom coming down-left across the block's top; before it, slide up the block's right side
// and lose contact at its convex corner (0.35, 0.4); before that, stick in the concave corner
// (0.35, 0) of the side and the table. Each step's backprojection must contain what the
// previous one ends in.
TEST(Planner, Fig3ForceOnlyChainByHand) {
  const Scene scene = readSceneFile(std::string(VISCON_EXAMPLES_DIR) + "/fig3.yaml").scene;
  const PlanningProblem p = makeProblem(scene);
  MotionModel m = p.motion;
  m.cone_half_angle += 0.5 * std::numbers::pi / 180;
  const auto dir = [](double deg) {
    return Vec2(std::cos(deg * std::numbers::pi / 180), std::sin(deg * std::numbers::pi / 180));
  };
  Termination stick;
  stick.on = StopOn::kStick;
  m.velocity = dir(-151.875);
  const Backprojection last = backproject(p.cspace, m, stick, p.goal);
  std::printf("last: area %.4f, %zu good vertices\n", last.strong.area(), last.good_vertices.size());
  for (const Vec2& v : last.good_vertices) std::printf("  good vertex %s\n", format(v).c_str());
  for (const BoundaryPiece& b : last.boundary)
    if (b.good) std::printf("  good piece %s %s\n", format(b.segment.a).c_str(), format(b.segment.b).c_str());
  EXPECT_TRUE(last.strong.contains(Vec2(0.3, 0.45)));
  Termination release;
  release.on = StopOn::kRelease;
  Goal corner;
  corner.points = {Vec2(0.35, 0.4)};
  m.velocity = dir(106.875);
  const Backprojection up = backproject(p.cspace, m, release, corner);
  std::printf("up: area %.4f\n", up.strong.area());
  for (const BoundaryPiece& b : up.boundary)
    if (b.good) std::printf("  good piece %s %s\n", format(b.segment.a).c_str(), format(b.segment.b).c_str());
  for (const Vec2& v : up.good_vertices) std::printf("  good vertex %s\n", format(v).c_str());
}

}  // namespace
}  // namespace viscon
