#include "viscon/viz/plan_drawing.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "viscon/common/error.h"
#include "viz/png_probe.h"
#include "viz/svg_probe.h"
#include "viz/test_paths.h"

namespace viscon {
namespace {

using test::colourDistance;
using test::PngProbe;

std::string outPath(const std::string& name) { return test::outPath("viscon_viz_plan_test", name); }

Canvas makeCanvas() {
  Canvas c(PageTransform(Box(Vec2(0, 0), Vec2(4, 2)), 420, 220, Margins{10, 10, 10, 10}));
  c.setScaleBar(false);
  c.setLegendVisible(false);
  return c;
}

PngProbe::Rgba sample(const PngProbe& png, const Canvas& c, const Vec2& w) {
  const Vec2 p = c.transform().toPage(w);
  return png.pixel(int(p.x()), int(p.y()));
}

TEST(PlanDrawing, PreimagesAreShadedPerStepWithHoles) {
  Canvas c = makeCanvas();
  const Polygon outer({Vec2(0.2, 0.2), Vec2(1.8, 0.2), Vec2(1.8, 1.8), Vec2(0.2, 1.8)});
  const Polygon hole({Vec2(0.8, 0.8), Vec2(1.2, 0.8), Vec2(1.2, 1.2), Vec2(0.8, 1.2)});
  const Polygon second({Vec2(2.2, 0.2), Vec2(3.8, 0.2), Vec2(3.8, 1.8), Vec2(2.2, 1.8)});
  drawPreimages(c, {{1, {PolygonWithHoles(outer, {hole})}, ""},
                    {2, {PolygonWithHoles(second)}, "goal preimage"}});
  ASSERT_EQ(c.legend().size(), 2u);
  EXPECT_EQ(c.legend()[0].label, "preimage of step 1");
  const std::string path = outPath("preimages.png");
  c.writePng(path, 1.0);
  const PngProbe png(path);
  const ScenePalette pal;
  const Color white = Color::hex(0xffffff);
  EXPECT_LE(colourDistance(sample(png, c, Vec2(0.4, 0.4)), pal.preimage(0).over(white)), 3);
  EXPECT_LE(colourDistance(sample(png, c, Vec2(1.0, 0.9)), white), 3);  // in the hole
  EXPECT_LE(colourDistance(sample(png, c, Vec2(2.4, 0.4)), pal.preimage(1).over(white)), 3);
}

TEST(PlanDrawing, ConesAndTrajectoriesUseTheirColours) {
  Canvas c = makeCanvas();
  drawVelocityCones(c, {{Vec2(0.5, 1.0), Vec2(1, 0), 0.25, 1.0, "v*1"}});
  drawTrajectories(c, {{{Vec2(2.0, 1.5), Vec2(3.0, 1.5), Vec2(3.5, 1.0)}, true},
                       {{Vec2(2.0, 0.5), Vec2(3.0, 0.5)}, false}});
  ASSERT_EQ(c.legend().size(), 3u);
  EXPECT_EQ(c.legend()[1].label, "trajectory: success");
  EXPECT_EQ(c.legend()[2].label, "trajectory: failure");
  const std::string path = outPath("motion.png");
  c.writePng(path, 2.0);
  const PngProbe png(path);
  const ScenePalette pal;
  const Color white = Color::hex(0xffffff);
  auto at = [&](const Vec2& w) {
    const Vec2 p = 2.0 * c.transform().toPage(w);
    return png.pixel(int(p.x()), int(p.y()));
  };
  // Inside the cone off its axis: the translucent fill; outside its half-angle: white.
  EXPECT_LE(colourDistance(at(Vec2(1.2, 1.1)), pal.cone_fill.over(white)), 3);
  EXPECT_LE(colourDistance(at(Vec2(1.2, 1.3)), white), 3);
  // Success and failure strokes at the middle of their first segment: thin antialiased
  // lines, so compare hues: green dominates on the success, red on the failure.
  const PngProbe::Rgba ok = at(Vec2(2.5, 1.5)), bad = at(Vec2(2.5, 0.5));
  EXPECT_GT(ok.g - ok.r, 40);
  EXPECT_GT(bad.r - bad.g, 40);
  EXPECT_LT(ok.r + ok.g + ok.b, 3 * 230);  // not background
  EXPECT_LT(bad.r + bad.g + bad.b, 3 * 230);
}

TEST(PlanDrawing, RejectsBadCones) {
  Canvas c = makeCanvas();
  EXPECT_THROW(drawVelocityCones(c, {{Vec2(0, 0), Vec2(0, 0), 0.1, 1.0, ""}}), InputError);
  EXPECT_THROW(drawVelocityCones(c, {{Vec2(0, 0), Vec2(1, 0), std::numbers::pi / 2, 1.0, ""}}),
               InputError);
}

}  // namespace
}  // namespace viscon
