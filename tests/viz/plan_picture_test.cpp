#include "viscon/viz/plan_picture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "viscon/io/plan_reader.h"
#include "viscon/io/scene_reader.h"
#include "viscon/viz/scene_drawing.h"
#include "viz/png_probe.h"
#include "viz/svg_probe.h"
#include "viz/test_paths.h"

namespace viscon {
namespace {

const std::string kData = VISCON_SIM_DATA;

struct Case {
  Scene scene;
  Plan plan;
};

Case load(const std::string& scene, const std::string& plan) {
  return {readSceneFile(kData + "/" + scene).scene, readPlanFile(kData + "/" + plan)};
}

TEST(PlanPicture, EveryStepOfTheFig3PlanIsDrawn) {
  // A 3-step plan: cross S_A (2-D preimage), Type II along S_A (1-D preimage), stick.
  const Case c = load("fig3.yaml", "fig3_vision.json");
  ASSERT_EQ(c.plan.steps.size(), 3u);
  Canvas canvas = renderScene(c.scene);
  const std::size_t before = canvas.commandCount();
  const PlanDrawReport r = drawPlan(canvas, c.scene, c.plan);
  EXPECT_EQ(r.preimages, 3);
  EXPECT_EQ(r.cones, 3);
  EXPECT_EQ(r.expected_sets, 3);
  EXPECT_GT(canvas.commandCount(), before + 10);
  bool has_1d = false, has_expected = false;
  for (const LegendEntry& e : canvas.legend()) {
    has_1d = has_1d || e.label == "1-D preimage of step 2";
    has_expected = has_expected || e.label == "expected set E of a step";
  }
  EXPECT_TRUE(has_1d);
  EXPECT_TRUE(has_expected);
  const std::string svg = canvas.svg();
  EXPECT_TRUE(test::tagsBalanced(svg));
  EXPECT_GT(test::countShapes(svg), 40);
}

TEST(PlanPicture, PreimagesAndExpectedSetsAreThePlansOwn) {
  const Case c = load("fig3.yaml", "fig3_vision.json");
  const std::vector<PreimageDrawing> pre = planPreimages(c.plan);
  ASSERT_EQ(pre.size(), 3u);
  for (std::size_t i = 0; i < pre.size(); ++i) {
    const PlanStep& s = c.plan.steps[i];
    EXPECT_EQ(pre[i].step, int(i + 1));
    if (s.action == PlanStep::Action::kMove) {
      double area = 0;
      for (const PolygonWithHoles& p : pre[i].region) area += p.area();
      EXPECT_NEAR(area, s.preimageSize(), 1e-9 * std::max(1.0, area));
    } else {
      double length = 0;
      for (const auto& [a, b] : pre[i].segments) length += (b - a).norm();
      EXPECT_NEAR(length, s.preimageSize(), 1e-9);
      EXPECT_TRUE(pre[i].region.empty());
    }
  }
  const std::vector<ExpectedSetDrawing> sets = planExpectedSets(c.plan);
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_EQ(sets[2].segments.size(), c.plan.steps[2].expected_segments.size());
}

TEST(PlanPicture, ConesStartWhereTheirStepsStart) {
  const Case c = load("fig3.yaml", "fig3_vision.json");
  const std::vector<VelocityConeDrawing> cones = planCones(c.scene, c.plan, 0.2);
  ASSERT_EQ(cones.size(), 3u);
  const double theta = c.scene.uncertainty.control_cone_deg * std::numbers::pi / 180.0;
  EXPECT_EQ(cones[0].apex, c.scene.uncertainty.start_center);
  EXPECT_NEAR(cones[0].half_angle, theta, 1e-15);
  EXPECT_EQ(cones[1].half_angle, 0.0);  // Type II: the servo holds the ray
  EXPECT_EQ(cones[0].label, "v1");
  // Step k starts at the middle of a piece of step k−1's expected set: for step 3 the
  // piece nearest to where step 3 ends (the goal), not merely the longest.
  for (int k : {1, 2}) {
    bool at_a_middle = false;
    for (const Segment& e : c.plan.steps[k - 1].expected_segments)
      at_a_middle = at_a_middle || (cones[k].apex - 0.5 * (e.a + e.b)).norm() < 1e-12;
    EXPECT_TRUE(at_a_middle) << "cone " << k + 1;
  }
  const Segment& goal = c.plan.steps[2].expected_segments.front();
  double nearest = 1e9, chosen = 0;
  for (const Segment& e : c.plan.steps[1].expected_segments) {
    const double d = (0.5 * (e.a + e.b) - 0.5 * (goal.a + goal.b)).norm();
    if ((cones[2].apex - 0.5 * (e.a + e.b)).norm() < 1e-12) chosen = d;
    nearest = std::min(nearest, d);
  }
  EXPECT_LE(chosen, nearest + 0.3);  // a piece near the goal
  for (const VelocityConeDrawing& cone : cones) EXPECT_DOUBLE_EQ(cone.length, 0.2);
}

TEST(PlanPicture, VisionForceStepsHaveNoCommandedCone) {
  const Case c = load("fig4.yaml", "fig4_vision.json");
  ASSERT_EQ(c.plan.steps.size(), 2u);
  ASSERT_EQ(c.plan.steps[1].action, PlanStep::Action::kVisualCompliant);
  EXPECT_EQ(planCones(c.scene, c.plan, 0.1).size(), 1u);
  Canvas canvas = renderScene(c.scene);
  const PlanDrawReport r = drawPlan(canvas, c.scene, c.plan);
  EXPECT_EQ(r.cones, 1);
  EXPECT_EQ(r.preimages, 2);  // the guarded move's region and the contact edges
}

TEST(PlanPicture, ExpectedSetIsPaintedInItsColour) {
  Canvas c(PageTransform(Box(Vec2(0, 0), Vec2(4, 2)), 420, 220, Margins{10, 10, 10, 10}));
  c.setScaleBar(false);
  c.setLegendVisible(false);
  drawExpectedSets(c, {{1, {{Vec2(0.5, 1.0), Vec2(3.5, 1.0)}}, {}}});
  const std::string path = test::outPath("viscon_viz_plan_picture_test", "expected.png");
  c.writePng(path, 2.0);
  const test::PngProbe png(path);
  const Vec2 p = c.transform().toPage(Vec2(2.6, 1.0));
  EXPECT_LE(
      test::colourDistance(png.pixel(int(2 * p.x()), int(2 * p.y())), ScenePalette{}.expected), 8);
  const Vec2 q = c.transform().toPage(Vec2(2.6, 1.5));
  EXPECT_LE(test::colourDistance(png.pixel(int(2 * q.x()), int(2 * q.y())), Color::hex(0xffffff)),
            3);
}

TEST(PlanPicture, AnEmptyPlanDrawsNothing) {
  const Case c = load("fig3.yaml", "fig3_vision.json");
  Canvas canvas = renderScene(c.scene);
  const std::size_t before = canvas.commandCount();
  Plan empty;
  const PlanDrawReport r = drawPlan(canvas, c.scene, empty);
  EXPECT_EQ(r.preimages + r.cones + r.expected_sets, 0);
  EXPECT_EQ(canvas.commandCount(), before);
}

}  // namespace
}  // namespace viscon
