// The 1-D vision pipeline on its own (DESIGN §5): the model-world renderer and the
// extraction against closed forms of a scene simple enough to work out by hand, and the
// extraction against images written pixel by pixel.
//
// The scene: a camera at c = (0, 1) looking straight down (I = (1, 0), K = (0, 1)), focal
// length d_f = 0.05, 400 pixels over 0.04 m (pitch 1e-4, principal point 199.5). Eq. (1)
// gives a point (x, y) below the camera the pixel coordinate
//   u(x, y) = 199.5 + (d_f / pitch) x / (1 − y) = 199.5 + 500 x / (1 − y),
// and the depth along the optical axis 1 − y. A table (top y = 0, from x = −2 to 2) carries
// a block whose left side rises from its foot F = (0.05, 0) at 45° to a knee N = (0.15,
// 0.1), then more steeply (51°) to its top corner C = (0.27045, 0.25), whose image u =
// 379.8 lies inside pixel 380; its vertical right side hides the table behind it.
#include "viscon/sim/line_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "viscon/common/error.h"
#include "viscon/io/scene_reader.h"

namespace viscon {
namespace {

constexpr double kScale = 500.0;  // d_f / pitch
constexpr double kCx = 199.5;
const Vec2 kFoot(0.05, 0.0), kKnee(0.15, 0.1), kCorner(0.27045, 0.25);

double pixelOf(const Vec2& p) {
  return kCx + kScale * p.x() / (1.0 - p.y());
}

Scene blockScene() {
  const auto xy = [](const Vec2& p) {
    return "[" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + "]";
  };
  const std::string yaml = R"(version: 1
name: line_image
world:
  bounds: [-2.0, -0.2, 2.0, 1.2]
  obstacles:
    - {name: table, polygon: [[-2.0, -0.2], [2.0, -0.2], [2.0, 0.0], [-2.0, 0.0]]}
    - {name: block, polygon: [[0.05, 0.0], [0.27045, 0.0], )" +
                           xy(kCorner) + ", " + xy(kKnee) + R"(]}
robot: {point: [0, 0]}
camera: {center: [0, 1], look: [0, -1], focal_length: 0.05, pixels: 400, width: 0.04}
features:
  - {name: A, point: )" + xy(kCorner) +
                           R"(}
uncertainty:
  start: {center: [-0.3, 0.8], radius: 0.01}
  control_cone_deg: 5
  visual_px: 1.0
goal: {edge: {from: [-1.0, 0], to: [-0.5, 0]}}
planner: {sensing: [force, position, vision]}
)";
  return parseScene(yaml, "line_image").scene;
}

// The grey level the renderer gives a face with unit normal n: 0.25 + 0.6 |n · l|, with the
// light l = (K + 0.6 I) / |K + 0.6 I| = (0.6, 1) / √1.36 fixed to this camera.
double greyOf(const Vec2& n) {
  return 0.25 + 0.6 * std::abs(n.dot(Vec2(0.6, 1.0) / std::sqrt(1.36)));
}

TEST(LineImage, TheClosedFormCameraIsTheScenesCamera) {
  const Camera2D cam = sceneCamera(blockScene());
  for (const Vec2& p : {kFoot, kKnee, kCorner, Vec2(-0.3, 0.2)}) {
    EXPECT_NEAR(*cam.projectToPixel(p), pixelOf(p), 1e-9);
    EXPECT_NEAR(cam.depth(p), 1.0 - p.y(), 1e-12);
  }
}

TEST(LineImage, DepthAndGreyOfEveryPixelMatchTheirClosedForms) {
  const Scene s = blockScene();
  LineRenderer one_ray(s, 0.005, 1);  // one ray per pixel, through its centre u = i
  LineImage img;
  one_ray.renderScene(img);
  ASSERT_EQ(img.pixels(), 400);
  const double foot = pixelOf(kFoot), knee = pixelOf(kKnee), corner = pixelOf(kCorner);
  const double m = (kCorner.y() - kKnee.y()) / (kCorner.x() - kKnee.x());  // the upper slope
  int checked = 0;
  for (int i = 0; i < img.pixels(); ++i) {
    // Along the ray of pixel i, x = s (1 − y); each face's line then gives y in closed form.
    const double s_ray = (i - kCx) / kScale;
    double y;
    Vec2 normal;
    if (i < foot || i > corner) {  // the table y = 0 (behind the corner too)
      y = 0.0;
      normal = Vec2(0, 1);
    } else if (i < knee) {  // y = x − 0.05
      y = (s_ray - 0.05) / (1.0 + s_ray);
      normal = Vec2(-1, 1).normalized();
    } else {  // y = 0.1 + m (x − 0.15)
      y = (0.1 - 0.15 * m + m * s_ray) / (1.0 + m * s_ray);
      normal = Vec2(-m, 1).normalized();
    }
    const double depth = 1.0 - y, grey = greyOf(normal);
    EXPECT_NEAR(img.depth[i], depth, 2e-6) << "pixel " << i;
    EXPECT_NEAR(img.intensity[i], grey, 1e-6) << "pixel " << i;
    EXPECT_EQ(img.marker[i], 0.0f);
    ++checked;
  }
  EXPECT_EQ(checked, 400);
}

TEST(LineImage, EdgesAreTheImagesOfTheCornersInOrder) {
  const Scene s = blockScene();
  const Camera2D cam = sceneCamera(s);
  LineRenderer renderer(s, 0.005);
  LineImage img;
  renderer.renderScene(img);
  const LineReading r = readLineImage(cam, img);
  // The foot and the knee are creases (depth is continuous, the face turns); the top
  // corner occludes the table: a jump whose near depth is the corner's.
  ASSERT_EQ(r.edges.size(), 3u);
  EXPECT_EQ(r.edges[0].kind, LineEdge::kCrease);
  EXPECT_NEAR(r.edges[0].px, pixelOf(kFoot), 0.1);
  EXPECT_EQ(r.edges[1].kind, LineEdge::kCrease);
  EXPECT_NEAR(r.edges[1].px, pixelOf(kKnee), 0.1);
  EXPECT_EQ(r.edges[2].kind, LineEdge::kJump);
  // Sub-pixel from the grey levels of the two sides (0.33 and 0.71): 8 rays per pixel
  // quantise the corner pixel's coverage to 1/8.
  EXPECT_NEAR(r.edges[2].px, pixelOf(kCorner), 1.0 / 8 + 1e-6);
  EXPECT_NEAR(r.edges[2].depth, 1.0 - kCorner.y(), 2e-3);
  EXPECT_FALSE(r.marker_px.has_value());
  EXPECT_EQ(r.marker_coverage, 0.0);
  // The feature's image, measured from the reading near its predicted pixel.
  const auto a = measureFeature(r, *cam.projectToPixel(s.features[0].point));
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR(*a, pixelOf(kCorner), 1.0 / 8 + 1e-6);
}

// The marker, a disc of radius ρ at P̂ in front of everything: its image is the interval
// between the images of the two tangent rays from c, at angles ±asin(ρ / |P̂ − c|) about
// the ray to P̂; coverage is that interval's length and its centroid is its middle, each to
// the renderer's 1/8 px sampling at both ends.
TEST(LineImage, TheMarkersCoverageAndCentroidAreThoseOfItsTangentRays) {
  const Scene s = blockScene();
  const Camera2D cam = sceneCamera(s);
  const double rho = 0.004;
  LineRenderer renderer(s, rho);
  for (const Vec2& p : {Vec2(-0.1, 0.6), Vec2(-0.2, 0.3), Vec2(-0.02, 0.8)}) {
    LineImage img;
    renderer.render(p, img);  // the robot's reference point is P̂ (p̂ = 0)
    const LineReading r = readLineImage(cam, img);
    const Vec2 d = p - Vec2(0, 1);
    const double half = std::asin(rho / d.norm());
    const auto imageOf = [](const Vec2& dir) { return kCx + kScale * dir.x() / -dir.y(); };
    const Eigen::Rotation2Dd plus(half), minus(-half);
    const double u1 = imageOf(minus * d), u2 = imageOf(plus * d);
    const double lo = std::min(u1, u2), hi = std::max(u1, u2);
    ASSERT_TRUE(r.marker_px.has_value()) << p.transpose();
    EXPECT_NEAR(r.marker_coverage, hi - lo, 2.0 / 8) << p.transpose();
    EXPECT_NEAR(*r.marker_px, 0.5 * (lo + hi), 1.0 / 8) << p.transpose();
    // ... and within a small part of a pixel of eq. (1) of P̂ (the geometric shortcut).
    EXPECT_NEAR(*r.marker_px, pixelOf(p), 0.2) << p.transpose();
    // The edges are still the corners' (the marker hides none of them here).
    EXPECT_EQ(r.edges.size(), 3u) << p.transpose();
  }
}

// An image written pixel by pixel: a near flat face (depth 0.5, grey 0.8) on the left of a
// far one (depth 1, grey 0.3); pixel k shows the near face over a fraction a of its width.
// The edge is then at k − 0.5 + a exactly (pixel i spans [i − 0.5, i + 0.5]).
LineImage twoLevels(int k, double a) {
  LineImage img;
  img.resize(400);
  for (int i = 0; i < img.pixels(); ++i) {
    const bool near = i < k || (i == k && a >= 0.5);  // the pixel's centre ray
    img.depth[i] = near ? 0.5f : 1.0f;
    img.intensity[i] = static_cast<float>(i < k ? 0.8 : i > k ? 0.3 : 0.8 * a + 0.3 * (1 - a));
  }
  return img;
}

TEST(LineImage, AJumpIsLocatedByTheCoverageOfItsPixel) {
  const Camera2D cam = sceneCamera(blockScene());
  for (double a : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const LineReading r = readLineImage(cam, twoLevels(150, a));
    ASSERT_EQ(r.edges.size(), 1u) << a;
    EXPECT_EQ(r.edges[0].kind, LineEdge::kJump);
    EXPECT_NEAR(r.edges[0].px, 150 - 0.5 + a, 1e-5) << a;
    EXPECT_NEAR(r.edges[0].depth, 0.5, 1e-7);
  }
  // Equal grey levels: only the depth says where; the edge is between the last near and
  // the first far pixel, within half a pixel of the truth.
  LineImage flat = twoLevels(150, 0.3);
  for (float& g : flat.intensity) g = 0.5f;
  const LineReading r = readLineImage(cam, flat);
  ASSERT_EQ(r.edges.size(), 1u);
  EXPECT_NEAR(r.edges[0].px, 150 - 0.5 + 0.3, 0.5);
}

TEST(LineImage, TheMarkerIsTheCoverageWeightedCentroidWhenItIsWhole) {
  const Camera2D cam = sceneCamera(blockScene());
  LineImage img = twoLevels(300, 0.5);
  const float cover[] = {0.5f, 1.0f, 1.0f, 0.25f};
  for (int j = 0; j < 4; ++j) img.marker[100 + j] = cover[j];
  LineReading r = readLineImage(cam, img);
  ASSERT_TRUE(r.marker_px.has_value());
  EXPECT_NEAR(*r.marker_px, (100 * 0.5 + 101 + 102 + 103 * 0.25) / 2.75, 1e-9);
  EXPECT_NEAR(r.marker_coverage, 2.75, 1e-9);
  ASSERT_EQ(r.edges.size(), 1u);  // the jump at 300; none at the marker
  // Read for the marker alone: the same centroid and coverage, no edges.
  LineReadingOptions marker_only;
  marker_only.edges = false;
  const LineReading m = readLineImage(cam, img, marker_only);
  ASSERT_TRUE(m.marker_px.has_value());
  EXPECT_NEAR(*m.marker_px, (100 * 0.5 + 101 + 102 + 103 * 0.25) / 2.75, 1e-9);
  EXPECT_NEAR(m.marker_coverage, 2.75, 1e-9);
  EXPECT_TRUE(m.edges.empty());
  // Touching the image's end, or covering less than a quarter of a pixel: no image of P̂.
  img.marker[0] = 0.5f;
  EXPECT_FALSE(readLineImage(cam, img).marker_px.has_value());
  LineImage faint = twoLevels(300, 0.5);
  faint.marker[100] = 0.1f;
  faint.marker[101] = 0.1f;
  r = readLineImage(cam, faint);
  EXPECT_FALSE(r.marker_px.has_value());
  EXPECT_NEAR(r.marker_coverage, 0.2, 1e-7);
  // Rows of different lengths are an input error.
  img.marker.pop_back();
  EXPECT_THROW(readLineImage(cam, img), InputError);
}

TEST(LineImage, AFeatureIsTheNearestEdgeWithinTheSearchWindow) {
  LineReading r;
  r.edges = {{10.0, LineEdge::kJump, 1.0}, {14.0, LineEdge::kCrease, 1.0},
             {30.0, LineEdge::kJump, 1.0}};
  EXPECT_EQ(measureFeature(r, 11.5), 10.0);
  EXPECT_EQ(measureFeature(r, 12.5), 14.0);
  EXPECT_EQ(measureFeature(r, 27.0), 30.0);            // exactly at the 3 px window
  EXPECT_FALSE(measureFeature(r, 26.9).has_value());   // hidden: nothing within 3 px
  EXPECT_FALSE(measureFeature(r, 20.0, 5.0).has_value());
  EXPECT_EQ(measureFeature(r, 20.0, 6.0), 14.0);
}

}  // namespace
}  // namespace viscon
