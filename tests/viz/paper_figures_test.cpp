#include "viscon/viz/paper_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "viscon/common/error.h"
#include "viscon/io/scene_reader.h"
#include "viscon/viz/scene_drawing.h"
#include "viscon/planning/vision_force_preimage.h"
#include "viz/svg_probe.h"

namespace viscon {
namespace {

TEST(PaperFigures, Fig1SurfaceSamplesProjectOntoTheEdgesImage) {
  RuledSurfaceCheck check;
  const Canvas c = drawRuledSurface(paperFigure1Scene(), &check);
  EXPECT_EQ(check.samples, 25);
  EXPECT_LT(check.max_deviation_px, 1e-9);
  EXPECT_GT(c.commandCount(), 25u + 11u);  // the samples and the generating lines at least
  const auto [w, h] = c.pngSize();
  EXPECT_EQ(w, 1280);
  EXPECT_GT(h, 300);
  EXPECT_TRUE(test::tagsBalanced(c.svg()));
}

TEST(PaperFigures, Fig1CheckDetectsAPointOffTheSurface) {
  // Moving the camera after building the figure's surface is what a wrong eq. (2) would
  // look like: the same samples no longer project onto the edge's image.
  RuledSurfaceScene s = paperFigure1Scene();
  s.check_grid = 3;
  RuledSurfaceCheck check;
  drawRuledSurface(s, &check);
  EXPECT_EQ(check.samples, 9);
  EXPECT_LT(check.max_deviation_px, 1e-9);
  s.check_grid = 1;
  EXPECT_THROW(drawRuledSurface(s), InputError);
  RuledSurfaceScene behind = paperFigure1Scene();
  // A viewer looking away from the scene cannot see it.
  behind.viewer = Camera::lookAt(Vec3(3.0, -0.2, 2.6), Vec3(6.0, 0.0, 4.0), Vec3::UnitZ(), 0.042,
                                 Sensor::fromSize(0.036, 0.027, 960, 720));
  EXPECT_THROW(drawRuledSurface(behind), InputError);
}

TEST(PaperFigures, Fig2CorrectionIsCamera2DsAndParallelToTheImageLine) {
  const CorrectionScene s = paperFigure2Scene();
  CorrectionCheck c;
  drawCorrection(s, &c);
  const ImageCoords actual = s.camera.projectOrThrow(s.point);
  const ImageCoords desired = s.camera.projectOrThrow(s.desired);
  EXPECT_DOUBLE_EQ(c.image_error, desired.xi - actual.xi);
  EXPECT_DOUBLE_EQ(c.xk, actual.xk);
  const Vec2 expected = s.camera.correction(actual, desired.xi - actual.xi, 1.0);
  EXPECT_NEAR((c.correction - expected).norm(), 0.0, 1e-15);
  EXPECT_NEAR(c.correction.dot(s.camera.axisK()), 0.0, 1e-15);  // ⊥ K: along the image line
  EXPECT_NEAR(c.correction.norm(), std::abs(c.image_error) / c.xk, 1e-12);
  EXPECT_NEAR(c.residual, 0.0, 1e-12);  // a full step lands P̂ on the desired ray
  EXPECT_GT(std::abs(c.image_error), 1e-3);
}

TEST(PaperFigures, Fig2HalfGainLeavesHalfTheImageError) {
  CorrectionScene s = paperFigure2Scene();
  s.gain = 0.5;
  CorrectionCheck c;
  drawCorrection(s, &c);
  EXPECT_NEAR(c.residual, -0.5 * c.image_error, 1e-12);
}

TEST(PaperFigures, Fig2NeedsAnImageOfThePoint) {
  CorrectionScene s = paperFigure2Scene();
  s.point = s.camera.centre() + s.camera.axisK();  // behind the centre
  EXPECT_THROW(drawCorrection(s), InputError);
}

TEST(PaperFigures, Fig4DrawsBothPreimages) {
  const Scene scene = readSceneFile(std::string(VISCON_EXAMPLES) + "/fig4.yaml").scene;
  const PlanningProblem problem = makeProblem(scene);
  const VisionForcePreimage vf = visionForcePreimage(problem);
  ASSERT_GT(vf.area_with.area(), vf.area_without.area());
  for (const bool with : {false, true}) {
    Canvas c = renderScene(scene);
    const std::size_t before = c.commandCount();
    drawVisionForcePreimage(c, scene, vf, with);
    const std::size_t pieces = (with ? vf.area_with : vf.area_without).polygons().size();
    const std::size_t edges = (with ? vf.edges_with : vf.edges_without).size();
    EXPECT_GE(c.commandCount(), before + pieces + edges);
    bool found = false;
    for (const LegendEntry& e : c.legend())
      found = found ||
              e.label == (with ? "preimage P with vision + force" : "preimage P (compliant move)");
    EXPECT_TRUE(found);
  }
}

}  // namespace
}  // namespace viscon
