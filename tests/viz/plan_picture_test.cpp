#include "viscon/viz/plan_picture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "viscon/geometry/segment_distance.h"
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

// The fig3 plan's pixels, against the picture of the scene alone (same page): every sample
// point deep inside step 1's 2-D preimage is the scene's colour blended with the step's
// (its alpha), every point on a 1-D preimage or an expected segment and inside each cone
// is painted, and points far from all of the plan's elements are the scene's own. A few
// points may fall under a label ("P1" inside its piece), hence the fractions.
double fraction(int hits, int of) {
  return of > 0 ? double(hits) / of : 0.0;
}

int channelDistance(const test::PngProbe::Rgba& a, const test::PngProbe::Rgba& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

Color blend(const test::PngProbe::Rgba& under, const Color& over) {
  const auto mix = [&](int u, double o) { return (1 - over.a) * u / 255.0 + over.a * o; };
  return Color{mix(under.r, over.r), mix(under.g, over.g), mix(under.b, over.b), 1.0};
}

TEST(PlanPicture, EveryStepOfTheFig3PlanIsPaintedWhereItLies) {
  // A 3-step plan: cross S_A (2-D preimage), Type II along S_A (1-D preimage), stick.
  const Case c = load("fig3.yaml", "fig3_vision.json");
  ASSERT_EQ(c.plan.steps.size(), 3u);
  Canvas bare = renderScene(c.scene), drawn = renderScene(c.scene);
  const PlanDrawReport r = drawPlan(drawn, c.scene, c.plan);
  EXPECT_EQ(r.preimages, 3);
  EXPECT_EQ(r.cones, 3);
  EXPECT_EQ(r.expected_sets, 3);
  bool has_1d = false, has_expected = false;
  for (const LegendEntry& e : drawn.legend()) {
    has_1d = has_1d || e.label == "1-D preimage of step 2";
    has_expected = has_expected || e.label == "expected set E of a step";
  }
  EXPECT_TRUE(has_1d);
  EXPECT_TRUE(has_expected);
  EXPECT_TRUE(test::tagsBalanced(drawn.svg()));

  for (Canvas* k : {&bare, &drawn}) k->setLegendVisible(false);
  const std::string bare_png = test::outPath("viscon_viz_plan_picture_test", "fig3_bare.png");
  const std::string plan_png = test::outPath("viscon_viz_plan_picture_test", "fig3_plan.png");
  bare.writePng(bare_png, 2.0);
  drawn.writePng(plan_png, 2.0);
  const test::PngProbe under(bare_png), over(plan_png);
  ASSERT_EQ(under.width(), over.width());
  const PageTransform& page = drawn.transform();
  const auto pixels = [&](const Vec2& world) {
    const Vec2 p = 2.0 * page.toPage(world);
    return std::pair{under.pixel(int(p.x()), int(p.y())), over.pixel(int(p.x()), int(p.y()))};
  };

  const std::vector<PreimageDrawing> pre = planPreimages(c.plan);
  const std::vector<ExpectedSetDrawing> sets = planExpectedSets(c.plan);
  const double size = 0.1 * std::max(c.scene.bounds.width(), c.scene.bounds.height());
  const std::vector<VelocityConeDrawing> cones = planCones(c.scene, c.plan, size);
  std::vector<Segment> lines, region_edges;
  for (const PreimageDrawing& d : pre)
    for (const auto& [a, b] : d.segments) lines.push_back({a, b});
  for (const ExpectedSetDrawing& d : sets)
    for (const auto& [a, b] : d.segments) lines.push_back({a, b});
  // Step 1's region, and every step's (step 3 ends in a stick, whose 2-D preimage overlaps
  // step 1's): a point deep in step 1's region and outside the others shows step 1's tint.
  const std::vector<PolygonWithHoles>& region = pre[0].region;
  ASSERT_FALSE(region.empty());
  std::vector<const PolygonWithHoles*> others;
  for (std::size_t k = 1; k < pre.size(); ++k)
    for (const PolygonWithHoles& piece : pre[k].region) others.push_back(&piece);
  for (const PreimageDrawing& d : pre)
    for (const PolygonWithHoles& piece : d.region) {
      std::vector<const Polygon*> rings{&piece.outer()};
      for (const Polygon& h : piece.holes()) rings.push_back(&h);
      for (const Polygon* ring : rings)
        for (std::size_t i = 0; i < ring->vertices().size(); ++i)
          region_edges.push_back(
              {ring->vertices()[i], ring->vertices()[(i + 1) % ring->vertices().size()]});
    }
  const auto nearest = [](const std::vector<Segment>& segments, const Vec2& p) {
    double d = std::numeric_limits<double>::infinity();
    for (const Segment& s : segments) d = std::min(d, distanceToSegment(p, s));
    return d;
  };

  const double margin = 8.0 / page.toPageLength(1.0);  // 8 points, in metres
  int deep = 0, tinted = 0, far = 0, untouched = 0;
  const ScenePalette palette;
  const Color colour = palette.preimage(0);
  for (double x = c.scene.bounds.xmin; x <= c.scene.bounds.xmax; x += margin)
    for (double y = c.scene.bounds.ymin; y <= c.scene.bounds.ymax; y += margin) {
      const Vec2 p(x, y);
      if (nearest(lines, p) < margin) continue;
      bool near_cone = false;
      for (const VelocityConeDrawing& k : cones)
        near_cone = near_cone || (p - k.apex).norm() < k.length + 3 * margin;
      if (near_cone || nearest(region_edges, p) < margin) continue;
      bool inside = false, in_other = false;
      for (const PolygonWithHoles& piece : region)
        inside = inside || piece.locate(p) == Containment::kInside;
      for (const PolygonWithHoles* piece : others)
        in_other = in_other || piece->locate(p) != Containment::kOutside;
      if (in_other) continue;
      const auto [u, o] = pixels(p);
      if (inside) {
        ++deep;
        tinted += test::colourDistance(o, blend(u, colour)) <= 3 ? 1 : 0;
      } else {
        ++far;
        untouched += channelDistance(u, o) <= 2 ? 1 : 0;
      }
    }
  EXPECT_GE(deep, 20);
  EXPECT_GE(fraction(tinted, deep), 0.9) << tinted << " of " << deep;
  EXPECT_GE(far, 200);
  EXPECT_GE(fraction(untouched, far), 0.97) << untouched << " of " << far;

  // On the segments, except where the scene's goal (drawn above the plan) covers them.
  int on_lines = 0, painted = 0;
  for (const Segment& s : lines)
    for (double t : {0.25, 0.5, 0.75}) {
      const auto [u, o] = pixels(s.a + t * (s.b - s.a));
      if (test::colourDistance(u, palette.goal) <= 3) continue;
      ++on_lines;
      painted += channelDistance(u, o) > 10 ? 1 : 0;
    }
  EXPECT_GE(on_lines, 12);
  EXPECT_GE(fraction(painted, on_lines), 0.9) << painted << " of " << on_lines;
  for (const VelocityConeDrawing& k : cones) {
    const auto [u, o] = pixels(k.apex + 0.6 * k.length * k.velocity.normalized());
    EXPECT_GT(channelDistance(u, o), 10) << "cone " << k.label;
  }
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
