#include "viscon/viz/scene_drawing.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "viscon/io/scene_reader.h"
#include "viz/png_probe.h"
#include "viz/svg_probe.h"
#include "viz/test_paths.h"

namespace viscon {
namespace {

using test::colourDistance;
using test::PngProbe;

std::string outPath(const std::string& name) { return test::outPath("viscon_viz_scene_test", name); }

// A table, a box on it, a camera looking straight down at the right half, one feature on
// the table top and a goal edge beside it; the start ball is far left, out of view.
Scene knownScene() {
  Scene s;
  s.name = "known";
  s.bounds = {-1.0, 0.0, 1.0, 1.5};
  s.obstacles = {{"table", {Vec2(-1, 0), Vec2(1, 0), Vec2(1, 0.2), Vec2(-1, 0.2)}},
                 {"box", {Vec2(-0.6, 0.2), Vec2(-0.2, 0.2), Vec2(-0.2, 0.6), Vec2(-0.6, 0.6)}}};
  SceneCamera cam;
  cam.center = Vec2(0.6, 1.4);
  cam.look = Vec2(0, -1);
  cam.focal_length = 0.05;
  cam.pixels = 1024;
  cam.width = 0.04;
  s.camera = cam;
  s.features = {{"A", Vec2(0.3, 0.2)}};
  s.uncertainty.start_center = Vec2(-0.6, 1.1);
  s.uncertainty.start_radius = 0.08;
  s.goal.kind = SceneGoal::Kind::kEdge;
  s.goal.from = Vec2(0.2, 0.2);
  s.goal.to = Vec2(0.4, 0.2);
  return s;
}

SceneDrawOptions bareOptions() {
  SceneDrawOptions o;
  o.labels = false;
  o.legend = false;
  o.title = false;
  return o;
}

int svgPaths(const Scene& scene, const SceneDrawOptions& options, const std::string& name,
             SceneDrawReport* report = nullptr) {
  Canvas canvas = renderScene(scene, options, report);
  canvas.setScaleBar(false);
  const std::string path = outPath(name);
  canvas.writeSvg(path);
  const std::string svg = test::readText(path);
  EXPECT_TRUE(test::tagsBalanced(svg)) << name;
  return test::countShapes(svg) - 1;  // less the white page
}

TEST(SceneDrawing, ViewBoxHoldsBoundsAndCamera) {
  Scene s = knownScene();
  s.camera->center = Vec2(1.5, 2.0);  // outside the bounds
  const Box b = sceneViewBox(s);
  EXPECT_LE(b.lo().x(), -1.0);
  EXPECT_LE(b.lo().y(), 0.0);
  EXPECT_GE(b.hi().x(), 1.5);
  EXPECT_GE(b.hi().y(), 2.0);
  // The sensor (0.04 m wide, 0.05 m below the centre) sticks out 0.02 m to the right;
  // then 3 % of the larger side (2.52 m along x) of padding.
  EXPECT_NEAR(b.hi().x(), 1.52 + 0.03 * 2.52, 1e-12);
  EXPECT_NEAR(b.hi().y(), 2.0 + 0.03 * 2.52, 1e-12);
}

TEST(SceneDrawing, SvgHasOnePathPerDrawnObject) {
  SceneDrawReport report;
  // Outside-bounds shading 1, bounds 1, obstacles 2, field of view 1 + its 2 rays, sensor 1,
  // camera centre 1, surface of A: band 1 + ray segment 1 + feature and image dots 2,
  // start ball 1 + centre dot 1, goal edge 1.
  EXPECT_EQ(svgPaths(knownScene(), bareOptions(), "known.svg", &report), 16);
  EXPECT_EQ(report.obstacles, 2);
  EXPECT_EQ(report.surfaces, 1);
  EXPECT_EQ(report.surfaces_in_view, 1);
  EXPECT_TRUE(report.camera);
  EXPECT_TRUE(report.notes.empty());

  Scene more = knownScene();
  more.obstacles.push_back({"peg", {Vec2(0.7, 0.9), Vec2(0.9, 0.9), Vec2(0.8, 1.0)}});
  EXPECT_EQ(svgPaths(more, bareOptions(), "more_obstacles.svg"), 16 + 1);
  more.features.push_back({"B", Vec2(-0.2, 0.6)});
  EXPECT_EQ(svgPaths(more, bareOptions(), "more_features.svg", &report), 16 + 1 + 4);
  EXPECT_EQ(report.surfaces, 2);
  EXPECT_EQ(report.surfaces_in_view, 1);  // B's image is off the sensor
  more.robot.shape = {Vec2(-0.05, 0), Vec2(0.05, 0), Vec2(0.05, 0.1), Vec2(-0.05, 0.1)};
  // The robot at the start: its shape and P̂.
  EXPECT_EQ(svgPaths(more, bareOptions(), "robot.svg"), 16 + 1 + 4 + 2);
}

TEST(SceneDrawing, CSpaceAddsTheCObstacles) {
  SceneDrawOptions o = bareOptions();
  o.cspace = true;
  SceneDrawReport report;
  // Point robot: the C-obstacles are the obstacles; box and table touch, so their union
  // is one piece.
  EXPECT_EQ(svgPaths(knownScene(), o, "cspace_point.svg", &report), 16 + 1);
  EXPECT_EQ(report.cobstacles, 1);
  EXPECT_TRUE(report.notes.empty());

  // A 0.1 m square robot: O ⊕ (−R) grows the box by the robot's extent.
  Scene s = knownScene();
  s.robot.shape = {Vec2(-0.05, 0), Vec2(0.05, 0), Vec2(0.05, 0.1), Vec2(-0.05, 0.1)};
  s.robot.point = Vec2(0, 0.1);
  svgPaths(s, o, "cspace_square.svg", &report);
  EXPECT_EQ(report.cobstacles, 1);
}

TEST(SceneDrawing, NoCameraMeansNoSurfacesAndANote) {
  Scene s = knownScene();
  s.camera.reset();
  SceneDrawReport report;
  EXPECT_EQ(svgPaths(s, bareOptions(), "no_camera.svg", &report), 16 - 9);
  EXPECT_FALSE(report.camera);
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_NE(report.notes[0].find("no camera"), std::string::npos);
}

TEST(SceneDrawing, FeatureBehindTheCameraIsSkippedWithANote) {
  Scene s = knownScene();
  s.features.push_back({"behind", Vec2(0.6, 1.45)});  // above a camera looking down
  SceneDrawReport report;
  EXPECT_EQ(svgPaths(s, bareOptions(), "behind.svg", &report), 16);
  EXPECT_EQ(report.surfaces, 1);
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_NE(report.notes[0].find("behind"), std::string::npos) << report.notes[0];
}

TEST(SceneDrawing, PngShowsObjectsWhereTheTransformPutsThem) {
  const Scene s = knownScene();
  const SceneDrawOptions options;  // the full picture, labels and legend included
  const Canvas canvas = renderScene(s, options);
  const std::string path = outPath("known.png");
  canvas.writePng(path, 2.0);
  const PngProbe png(path);
  EXPECT_EQ(png.width(), 2 * 760);
  EXPECT_EQ(std::make_pair(png.width(), png.height()), canvas.pngSize(2.0));
  EXPECT_NEAR(png.height(), 2 * canvas.transform().pageHeight(), 1.0);

  auto at = [&](const Vec2& w) {
    const Vec2 p = 2.0 * canvas.transform().toPage(w);
    return png.pixel(int(p.x()), int(p.y()));
  };
  const ScenePalette& pal = options.palette;
  EXPECT_LE(colourDistance(at(Vec2(-0.5, 0.3)), pal.obstacle_fill), 3);  // inside the box
  EXPECT_LE(colourDistance(at(Vec2(0.0, 0.1)), pal.obstacle_fill), 3);   // inside the table
  EXPECT_LE(colourDistance(at(Vec2(-0.6, 1.1)), pal.start_stroke), 3);   // ball centre dot
  EXPECT_LE(colourDistance(at(Vec2(-0.64, 1.1)), pal.start_fill.over(pal.background)), 3);
  EXPECT_LE(colourDistance(at(Vec2(-0.8, 1.3)), pal.background), 3);  // empty space
  // In the field of view, away from the surface: the wedge's tint.
  EXPECT_LE(colourDistance(at(Vec2(0.8, 0.8)), pal.fov_fill.over(pal.background)), 3);
  // Along A's visual surface, halfway to the camera.
  const Vec2 mid = 0.5 * (Vec2(0.3, 0.2) + Vec2(0.6, 1.4));
  EXPECT_LE(colourDistance(at(mid), pal.surface(0)), 40);
}

TEST(SceneDrawing, RendersTheExampleSceneFile) {
  const SceneReadResult r = readSceneFile(std::string(VISCON_TEST_DATA) + "/peg_in_hole.yaml");
  SceneDrawReport report;
  SceneDrawOptions o;
  o.cspace = true;
  const Canvas canvas = renderScene(r.scene, o, &report);
  EXPECT_EQ(report.obstacles, 2);
  EXPECT_EQ(report.surfaces, 2);
  EXPECT_EQ(report.surfaces_in_view, 2);
  EXPECT_TRUE(report.notes.empty());
  canvas.writeSvg(outPath("peg_in_hole.svg"));
  canvas.writePng(outPath("peg_in_hole.png"));
  EXPECT_EQ(PngProbe(outPath("peg_in_hole.png")).width(), 1520);
  EXPECT_GE(canvas.legend().size(), 8u);
}

}  // namespace
}  // namespace viscon
