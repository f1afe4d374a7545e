#include "demo_fig1.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "svg_writer.h"
#include "viscon/camera/camera.h"
#include "viscon/common/error.h"
#include "viscon/surfaces/visual_surface.h"

namespace viscon::app {

namespace {

// The scene of the paper's Fig. 1: a block on a table seen by a fixed camera; the block's
// top front edge X(tau) and its image X'(tau) span the ruled surface S(tau, lambda).
struct Fig1Scene {
  Camera camera = Camera::lookAt(Vec3(0.9, -1.6, 1.3), Vec3(0.0, 0.0, 0.15), Vec3::UnitZ(),
                                 0.8, Sensor::fromSize(0.55, 0.41, 640, 480));
  Vec3 edge_from{-0.30, -0.15, 0.30};
  Vec3 edge_to{0.35, -0.10, 0.30};
  // Block corners: the edge is its top front edge.
  std::array<Vec3, 8> block{{{-0.30, -0.15, 0.0}, {0.35, -0.10, 0.0}, {0.35, 0.30, 0.0},
                             {-0.30, 0.25, 0.0}, {-0.30, -0.15, 0.30}, {0.35, -0.10, 0.30},
                             {0.35, 0.30, 0.30}, {-0.30, 0.25, 0.30}}};
};

}  // namespace

int runFig1Demo(const std::string& out_dir, bool quiet) {
  const Fig1Scene scene;
  const Camera& cam = scene.camera;
  const VisualSurface surface(cam, SegmentFeature(scene.edge_from, scene.edge_to),
                              SurfaceOptions{0.0, 1.0, "top front edge"});

  std::printf("viscon demo: the paper's Fig. 1 (eq. 1 and eq. 2)\n");
  std::printf("camera: centre c = (%.3f, %.3f, %.3f) m, d_f = %.3f m, %d x %d pixels\n",
              cam.centre().x(), cam.centre().y(), cam.centre().z(), cam.focalLength(),
              cam.sensor().pixels_u, cam.sensor().pixels_v);
  const ImageCoords a = cam.projectOrThrow(scene.edge_from, "edge start");
  const ImageCoords b = cam.projectOrThrow(scene.edge_to, "edge end");
  std::printf("edge X(tau): (%.3f, %.3f, %.3f) -> (%.3f, %.3f, %.3f) m\n", scene.edge_from.x(),
              scene.edge_from.y(), scene.edge_from.z(), scene.edge_to.x(), scene.edge_to.y(),
              scene.edge_to.z());
  std::printf("image X'(tau): (X'_I, X'_J) = (%.5f, %.5f) -> (%.5f, %.5f) m on the image plane\n",
              a.xi, a.xj, b.xi, b.xj);

  // Sample S(tau, lambda) on a grid; every sample must project onto X'(tau).
  const int n = 5;
  double worst_px = 0;
  int samples = 0;
  if (!quiet) std::printf("\n  tau  lambda        S(tau, lambda) [m]          pixel (u, v)   |d| px\n");
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) {
    const double tau = double(i) / (n - 1);
    const Vec2 target = *cam.projectToPixel(surface.featurePoint(tau));
    for (int j = 0; j < n; ++j) {
      const double lambda = double(j) / (n - 1);
      const Vec3 s = surface.point(tau, lambda);
      const Vec2 px = *cam.projectToPixel(s);
      const double d = (px - target).norm();
      worst_px = std::max(worst_px, d);
      ++samples;
      points.push_back(s);
      if (!quiet)
        std::printf("  %.2f  %.2f   (%8.4f, %8.4f, %8.4f)   (%7.2f, %7.2f)   %.1e\n", tau,
                    lambda, s.x(), s.y(), s.z(), px.x(), px.y(), d);
    }
  }
  const bool ok = worst_px < 1e-6;
  std::printf("\n%s %d samples project onto the edge's image (max deviation %.2e px)\n",
              ok ? "all" : "NOT all", samples, worst_px);

  // Draw the scene from a second, viewing camera whose pixels are SVG coordinates.
  const Camera viewer = Camera::lookAt(Vec3(3.0, -0.2, 2.6), Vec3(0.3, -0.75, 0.65),
                                       Vec3::UnitZ(), 0.042, Sensor::fromSize(0.036, 0.027, 960, 720));
  const auto P = [&](const Vec3& X) { return *viewer.projectToPixel(X); };
  SvgWriter svg(960, 720);
  svg.text(Vec2(20, 34), "Fig. 1: visual constraint surface S(tau, lambda) = X(tau) + lambda (X'(tau) - X(tau))", 18);
  const std::array<std::pair<int, int>, 12> box_edges{
      {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
  for (auto [u, v] : box_edges) svg.line(P(scene.block[u]), P(scene.block[v]), "#888", 1.2);
  // The sensor rectangle on the image plane.
  const double hw = cam.sensor().width() / 2, hh = cam.sensor().height() / 2;
  std::vector<Vec2> plane;
  for (const Vec2& corner : {Vec2(-hw, -hh), Vec2(hw, -hh), Vec2(hw, hh), Vec2(-hw, hh)})
    plane.push_back(P(cam.imagePoint(ImageCoords{corner.x(), corner.y(), 1.0})));
  svg.polygon(plane, "#9ec5e8", 0.35, "#4a7fb0");
  svg.text(plane[1] + Vec2(6, 14), "image plane", 14, "#4a7fb0");
  // The ruled surface between the edge and its image, and some generating lines.
  svg.polygon({P(surface.point(0, 0)), P(surface.point(1, 0)), P(surface.point(1, 1)),
               P(surface.point(0, 1))},
              "#f0a030", 0.35);
  for (int i = 0; i <= 10; ++i) {
    const double tau = i / 10.0;
    svg.line(P(surface.point(tau, 0)), P(surface.point(tau, 1)), "#c07010", 0.7);
  }
  for (double tau : {0.0, 1.0}) {
    svg.line(P(surface.point(tau, 1)), P(cam.centre()), "#555", 1.0, "4 4");
  }
  svg.line(P(scene.edge_from), P(scene.edge_to), "#c0392b", 3.5);
  svg.line(P(surface.point(0, 1)), P(surface.point(1, 1)), "#1f5fa0", 3.0);
  for (const Vec3& s : points) svg.circle(P(s), 3.0, "#222");
  svg.circle(P(cam.centre()), 5.0, "#000");
  svg.text(P(cam.centre()) + Vec2(8, -6), "centre of projection c", 14);
  svg.text(P(surface.point(1.0, 0)) + Vec2(0, 22), "edge X(tau)", 15, "#c0392b", "middle");
  svg.text(P(surface.point(0.0, 1)) + Vec2(-8, -8), "image X'(tau)", 15, "#1f5fa0", "end");
  svg.text(P(surface.point(1.0, 0.5)) + Vec2(0, 28), "S(tau, lambda)", 15, "#a05a00", "middle");
  svg.text(Vec2(20, 700), "dots: samples of S on a 5 x 5 grid of (tau, lambda); dashed: rays to c",
           13, "#444");

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError("--out '" + out_dir + "': cannot create folder: " + ec.message());
  const std::string path = (std::filesystem::path(out_dir) / "fig1.svg").string();
  svg.save(path);
  std::printf("wrote %s\n", path.c_str());
  return ok ? 0 : 1;
}

}  // namespace viscon::app
