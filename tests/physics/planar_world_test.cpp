// The physics world of planar scenes: the generated MuJoCo model, the generalized damper
// against its closed forms, the force sensor, and the rendered 1-D image against eq. (1)
// and the model world's ray-cast image.
#include "viscon/physics/planar_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "viscon/common/error.h"
#include "viscon/geometry/polygon.h"
#include "viscon/io/scene_reader.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/sim/line_image.h"

namespace viscon::physics {
namespace {

std::string examples() {
  return VISCON_EXAMPLES_DIR;
}

Scene fig3() {
  return readSceneFile(examples() + "/fig3.yaml").scene;
}

// A frictional table: the top edge y = 0, from x = −1 to 1.
Scene table(double mu) {
  const std::string yaml = R"(version: 1
name: table
world:
  bounds: [-1.0, -0.2, 1.0, 1.0]
  obstacles:
    - {name: table, polygon: [[-1.0, -0.2], [1.0, -0.2], [1.0, 0.0], [-1.0, 0.0]]}
robot: {point: [0, 0]}
uncertainty:
  start: {center: [0, 0.5], radius: 0.01}
  control_cone_deg: 5
  friction: )" + std::to_string(mu) + R"(
goal: {edge: {from: [-0.5, 0], to: [0.5, 0]}}
planner: {sensing: [force, position]}
)";
  return parseScene(yaml, "table").scene;
}

TEST(Triangulate, EarClippingCoversThePolygon) {
  // The fig3 block (a U): 8 vertices, 6 triangles whose areas sum to the polygon's.
  const std::vector<Vec2> u{{-0.5, 0}, {0.35, 0}, {0.35, 0.4}, {0.05, 0.4},
                            {0.05, 0.2}, {-0.05, 0.2}, {-0.05, 0.4}, {-0.5, 0.4}};
  const auto t = triangulate(u);
  ASSERT_EQ(t.size(), 6u);
  double area = 0;
  for (const auto& tri : t) {
    const Vec2 a = u[tri[0]], b = u[tri[1]], c = u[tri[2]];
    const double s = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    EXPECT_GT(s, 0.0);
    area += s;
  }
  EXPECT_NEAR(area, 0.85 * 0.4 - 0.1 * 0.2, 1e-12);
}

// The generated model's obstacles are the scene's polygons: with the robot's sphere (radius
// r) placed at rest beside the middle of every free obstacle edge, it is touched when its
// centre is 0.9 r from the edge, with the force along the edge's outward normal, and not
// at 1.1 r. Edges whose outside is another obstacle (the block standing on the table) are
// not free and are skipped.
TEST(PlanarWorld, EveryExamplesObstaclesAreWhereTheSceneSays) {
  for (const char* name : {"fig3.yaml", "fig4.yaml"}) {
    const Scene s = readSceneFile(examples() + "/" + name).scene;
    PlanarWorld w(s);
    const double r = w.options().robot_radius;
    ASSERT_GT(r, 0.0);
    std::vector<Polygon> polygons;
    for (const SceneObstacle& o : s.obstacles) polygons.push_back(Polygon::anyOrientation(o.polygon));
    const auto inObstacle = [&](const Vec2& p) {
      for (const Polygon& poly : polygons)
        if (poly.contains(p)) return true;
      return false;
    };
    int probed = 0;
    for (const Polygon& poly : polygons) {
      const std::vector<Vec2>& v = poly.vertices();
      for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec2 a = v[i], b = v[(i + 1) % v.size()];
        const Vec2 t = (b - a).normalized(), n(t.y(), -t.x());  // outward (counter-clockwise)
        const Vec2 mid = 0.5 * (a + b);
        if (inObstacle(mid + 2 * r * n) || !s.bounds.contains(mid + 2 * r * n)) continue;
        w.place(mid + 0.9 * r * n - s.robot.point);
        const PlanarTouch in = w.touch();
        EXPECT_TRUE(in.obstacle) << name << " edge " << a.transpose() << " -> " << b.transpose();
        EXPECT_GT(in.force.normalized().dot(n), std::cos(0.01)) << name << " edge " << i;
        w.place(mid + 1.1 * r * n - s.robot.point);
        EXPECT_FALSE(w.touch().obstacle) << name << " edge " << i;
        ++probed;
      }
    }
    EXPECT_GE(probed, 6) << name;
  }
}

TEST(PlanarWorld, FreeFlightReachesTheCommandedVelocity) {
  PlanarWorld w(fig3());
  w.place(Vec2(0.5, 1.0));
  const Vec2 v(-0.1, -0.05);
  w.command(v);
  w.step(200);  // 0.1 s = 50 damper time constants
  EXPECT_LT((w.velocity() - v).norm(), 1e-9);
  const double t = w.time(), tau = w.options().actuator_time;
  // MuJoCo's Euler step updates the velocity first, v_k = v (1 − (1 − h/τ)^k), then the
  // position with it: x_N = x0 + v (t − τ + h) once the transient has died out.
  const double h = w.options().timestep;
  const Vec2 expected = Vec2(0.5, 1.0) + v * (t - tau + h);
  EXPECT_LT((w.position() - expected).norm(), 1e-9);
}

TEST(PlanarWorld, PushingIntoTheTableSensesTheDamperForce) {
  // Frictionless: F_n = k_v |v*·n|, directed along +y (into free space); the point slides
  // at v*·t.
  PlanarWorld w(table(0.0));
  const double r = w.options().robot_radius;
  w.place(Vec2(0.0, r + 1e-4));
  const Vec2 v(0.05, -0.1);
  w.command(v);
  w.step(400);
  const PlanarTouch t = w.touch();
  ASSERT_TRUE(t.obstacle);
  EXPECT_FALSE(t.bounds);
  EXPECT_NEAR(t.force.y(), w.gain() * 0.1, 0.02 * w.gain() * 0.1);
  EXPECT_NEAR(t.force.x(), 0.0, 1e-3 * t.force.y());
  EXPECT_NEAR(w.velocity().x(), 0.05, 1e-3 * 0.05);
  EXPECT_NEAR(w.position().y(), r, 1e-3 * r);  // penetration under 0.1 % of the radius
}

TEST(PlanarWorld, CoulombFrictionSlidesAtTheGeneralizedDamperSpeed) {
  // μ = 0.3, v* = (0.1, −0.1): slides at |v*_t| − μ |v*_n| = 0.07 (ModelWorld::respond).
  PlanarWorld w(table(0.3));
  const double r = w.options().robot_radius;
  w.place(Vec2(-0.5, r));
  w.command(Vec2(0.1, -0.1));
  w.step(1000);
  // Stiff soft contacts chatter by micrometres while sliding; the mean speed over 0.5 s is
  // the Coulomb one.
  const double x0 = w.position().x(), t0 = w.time();
  w.step(1000);
  EXPECT_NEAR((w.position().x() - x0) / (w.time() - t0), 0.07, 0.005 * 0.07);
  EXPECT_NEAR(w.position().y(), r, 0.01 * r);
  // Inside the friction cone it sticks: v* = (0.02, −0.1), |v_t| < μ |v_n|.
  w.place(Vec2(-0.5, r));
  w.command(Vec2(0.02, -0.1));
  w.step(2000);
  EXPECT_LT(std::abs(w.velocity().x()), 2e-3 * 0.02);
}

TEST(PlanarWorld, TheBoundsAreWallsThatTheForceSensorTellsApart) {
  PlanarWorld w(table(0.0));
  w.place(Vec2(0.9, 0.5));
  w.command(Vec2(0.2, 0.0));
  w.step(2000);
  const PlanarTouch t = w.touch();
  EXPECT_TRUE(t.bounds);
  EXPECT_FALSE(t.obstacle);
  EXPECT_NEAR(w.position().x(), 1.0 - w.options().robot_radius, 1e-3);
}

TEST(PlanarWorld, BadOptionsAreNamed) {
  PlanarWorldOptions o;
  o.image_rows = 4;
  try {
    PlanarWorld w(fig3(), o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("image_rows"), std::string::npos);
  }
}

// The vision pipeline in both renderers against eq. (1): over random configurations in
// free space with P̂ in view and not occluded, the measured image offset of P̂ from each
// feature agrees with the projection to within visual_px, so every event (sign change) is
// placed within visual_px.
struct Agreement {
  int configs = 0, measured = 0;
  double max_error = 0, sum_sq = 0;
  int sign_mismatch = 0;
  Vec2 worst = Vec2::Zero();
  int missed = 0;  // configurations where P̂'s marker was not found
};

template <class Render>
Agreement agreement(const Scene& scene, double marker_radius, int configs, Render&& render,
                    unsigned seed) {
  const Camera2D cam = sceneCamera(scene);
  LineRenderer model(scene, marker_radius);
  // The features' images, measured once from the scene without the robot (they are static).
  LineImage image;
  model.renderScene(image);
  const LineReading empty = readLineImage(cam, image);
  std::vector<double> predicted, feature_px;
  for (const SceneFeature& f : scene.features) {
    if (!cam.inFieldOfView(f.point)) continue;
    const double p = *cam.projectToPixel(f.point);
    predicted.push_back(p);
    const auto m = measureFeature(empty, p);
    EXPECT_TRUE(m.has_value()) << "feature " << f.name << " not found near " << p;
    feature_px.push_back(m.value_or(p));
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(scene.bounds.xmin, scene.bounds.xmax),
      uy(scene.bounds.ymin, scene.bounds.ymax);
  RayShooter shooter(obstacleEdges(scene));
  const double r = model.markerRadius();
  Agreement a;
  while (a.configs < configs) {
    const Vec2 q(ux(rng), uy(rng));
    const Vec2 P = q + scene.robot.point;
    if (!cam.inFieldOfView(P)) continue;
    // The centroid of the marker's image is P̂'s image up to a perspective bias of order
    // (r / D)² (D: distance from the camera): keep the marker's angular radius ≤ 0.02 rad.
    if ((P - cam.centre()).norm() < 50.0 * r) continue;
    // ... and its image at least 1.2 px wide (a smaller one may cover under ¼ pixel of the
    // multisampled row: P̂ is then missed in that frame, which the executor tolerates).
    if (2.0 * r * cam.focalLength() / cam.depth(P) < 1.2 * cam.sensor().pixel_width) continue;
    {  // the whole marker in view
      const Vec2 to = P - cam.centre();
      const Vec2 side = 1.5 * r * Vec2(-to.y(), to.x()).normalized();
      if (!cam.inFieldOfView(P + side) || !cam.inFieldOfView(P - side)) continue;
    }
    // Visible and clear of obstacles by the marker's radius (in the image, too: the rays to
    // the marker's rim are not blocked).
    const Vec2 c = cam.centre();
    bool visible = true;
    for (double side : {-1.0, 0.0, 1.0}) {
      const Vec2 to = P - c;
      const Vec2 rim = P + side * r * Vec2(-to.y(), to.x()).normalized();
      const auto hit = shooter.shoot(c, rim - c);
      if (hit && hit->t < 1.0 + 2 * r / to.norm()) visible = false;
    }
    for (const Segment& s : shooter.segments()) {
      const Vec2 ab = s.b - s.a;
      const double t = std::clamp((P - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      if ((s.a + t * ab - P).norm() < 2 * r) visible = false;
    }
    if (!visible) continue;
    ++a.configs;
    LineImage img;
    render(q, img);
    const LineReading reading = readLineImage(cam, img);
    if (!reading.marker_px) {
      ++a.missed;  // a marker about a pixel wide can fall under the detection threshold
      continue;
    }
    const double p_hat = *cam.projectToPixel(P);
    for (std::size_t f = 0; f < feature_px.size(); ++f) {
      const double measured = *reading.marker_px - feature_px[f];
      const double exact = p_hat - predicted[f];
      const double e = std::abs(measured - exact);
      ++a.measured;
      if (e > a.max_error) a.worst = q;
      a.max_error = std::max(a.max_error, e);
      a.sum_sq += e * e;
      if (std::abs(exact) > scene.uncertainty.visual_px && (measured > 0) != (exact > 0))
        ++a.sign_mismatch;
    }
  }
  return a;
}

TEST(LinePipeline, ModelRendererAgreesWithProjection) {
  for (const char* name : {"fig3.yaml", "fig4.yaml"}) {
    const Scene s = readSceneFile(examples() + "/" + name).scene;
    const double r = 2e-3 * std::hypot(s.bounds.width(), s.bounds.height());
    LineRenderer model(s, r);
    const Agreement a = agreement(
        s, r, 1000, [&](const Vec2& q, LineImage& img) { model.render(q, img); }, 7);
    EXPECT_EQ(a.configs, 1000);
    EXPECT_EQ(a.missed, 0) << name;
    EXPECT_LE(a.max_error, s.uncertainty.visual_px) << name;
    EXPECT_EQ(a.sign_mismatch, 0) << name;
    std::printf("%s model renderer: %d offsets, max error %.3f px (at %g %g), rms %.3f px\n",
                name, a.measured, a.max_error, a.worst.x(), a.worst.y(),
                std::sqrt(a.sum_sq / std::max(a.measured, 1)));
  }
}

TEST(LinePipeline, MujocoRendererAgreesWithProjection) {
  std::string why;
  if (!offscreenAvailable(&why)) GTEST_SKIP() << "offscreen rendering unavailable: " << why;
  for (const char* name : {"fig3.yaml", "fig4.yaml"}) {
    const Scene s = readSceneFile(examples() + "/" + name).scene;
    PlanarWorld w(s);
    const Agreement a = agreement(
        s, w.options().robot_radius, 1000,
        [&](const Vec2& q, LineImage& img) {
          w.place(q);
          w.renderLine(img);
        },
        11);
    EXPECT_EQ(a.configs, 1000);
    EXPECT_LE(a.missed, 10) << name << ": P̂ missed in more than 1 % of the frames";
    EXPECT_LE(a.max_error, s.uncertainty.visual_px) << name;
    EXPECT_EQ(a.sign_mismatch, 0) << name;
    std::printf("%s MuJoCo renderer: P̂ missed in %d of %d frames\n", name, a.missed, a.configs);
    std::printf("%s MuJoCo renderer: %d offsets, max error %.3f px (at %g %g), rms %.3f px\n",
                name, a.measured, a.max_error, a.worst.x(), a.worst.y(),
                std::sqrt(a.sum_sq / std::max(a.measured, 1)));
  }
}

// A frame that renders only the robot's columns over the frame without the robot is the
// whole frame (the reference: every column rendered), pixel for pixel up to a sub-pixel
// flipped at the marker's rim, and gives the same reading.
TEST(LinePipeline, WindowedFramesAreWholeFrames) {
  std::string why;
  if (!offscreenAvailable(&why)) GTEST_SKIP() << "offscreen rendering unavailable: " << why;
  for (const char* name : {"fig3.yaml", "fig4.yaml"}) {
    const Scene s = readSceneFile(examples() + "/" + name).scene;
    const Camera2D cam = sceneCamera(s);
    PlanarWorldOptions whole_options;
    whole_options.render_window = false;
    PlanarWorld windowed(s), whole(s, whole_options);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> ux(s.bounds.xmin, s.bounds.xmax),
        uy(s.bounds.ymin, s.bounds.ymax);
    int compared = 0, marked = 0, narrow = 0;
    double worst_pixel = 0.0;
    while (compared < 300) {
      const Vec2 q(ux(rng), uy(rng));
      if (!cam.inFieldOfView(q + s.robot.point)) continue;
      windowed.place(q);
      windowed.step(1);
      if (windowed.touch().obstacle || windowed.touch().bounds) continue;
      whole.place(q);
      ++compared;
      if (const auto c = windowed.robotColumns(); c && c->second - c->first < 32) ++narrow;
      LineImage a, b;
      windowed.renderLine(a);
      whole.renderLine(b);
      ASSERT_EQ(a.pixels(), b.pixels());
      int differing = 0;
      for (int u = 0; u < a.pixels(); ++u) {
        const double d = std::max({std::abs(a.marker[u] - b.marker[u]),
                                   std::abs(a.intensity[u] - b.intensity[u])});
        worst_pixel = std::max(worst_pixel, d);
        if (d > 1e-6) ++differing;
        if (std::isfinite(b.depth[u])) EXPECT_NEAR(a.depth[u], b.depth[u], 1e-4 * b.depth[u]);
        else EXPECT_FALSE(std::isfinite(a.depth[u])) << u;
      }
      EXPECT_LE(differing, 2) << name << " at " << q.transpose();
      const LineReading ra = readLineImage(cam, a), rb = readLineImage(cam, b);
      ASSERT_EQ(ra.marker_px.has_value(), rb.marker_px.has_value()) << name << " at " << q.transpose();
      if (rb.marker_px) {
        ++marked;
        EXPECT_NEAR(*ra.marker_px, *rb.marker_px, 0.02) << name << " at " << q.transpose();
      }
      ASSERT_EQ(ra.edges.size(), rb.edges.size()) << name << " at " << q.transpose();
      for (std::size_t i = 0; i < ra.edges.size(); ++i)
        EXPECT_NEAR(ra.edges[i].px, rb.edges[i].px, 0.02) << i;
    }
    std::printf("%s: %d frames compared, P̂ seen in %d, window under 32 px in %d; largest pixel "
                "difference %.3f\n", name, compared, marked, narrow, worst_pixel);
    EXPECT_GT(marked, compared / 2);
    EXPECT_GT(narrow, compared / 2);  // the window is what was rendered, not the frame
  }
}

TEST(LinePipeline, MujocoAndModelImagesShowTheSameStructure) {
  std::string why;
  if (!offscreenAvailable(&why)) GTEST_SKIP() << "offscreen rendering unavailable: " << why;
  const Scene s = fig3();
  const Camera2D cam = sceneCamera(s);
  PlanarWorld w(s);
  LineRenderer model(s, w.options().robot_radius);
  LineImage a, b;
  w.place(Vec2(0.9, 1.4));  // the robot out of the picture's way
  w.renderLine(a);
  model.render(Vec2(0.9, 1.4), b);
  const LineReading ra = readLineImage(cam, a), rb = readLineImage(cam, b);
  for (const auto* r : {&ra, &rb}) {
    std::printf("edges:");
    for (const LineEdge& e : r->edges) std::printf(" %.2f%s", e.px, e.kind == LineEdge::kJump ? "j" : "c");
    std::printf("\n");
  }
  ASSERT_EQ(ra.edges.size(), rb.edges.size());
  for (std::size_t i = 0; i < ra.edges.size(); ++i) {
    EXPECT_EQ(ra.edges[i].kind, rb.edges[i].kind) << i;
    EXPECT_NEAR(ra.edges[i].px, rb.edges[i].px, 1.0) << i;
  }
  // Depth agrees with the ray-cast depth wherever both see an obstacle.
  int compared = 0;
  for (int u = 0; u < a.pixels(); ++u)
    if (std::isfinite(a.depth[u]) && std::isfinite(b.depth[u]) && a.marker[u] == 0 &&
        b.marker[u] == 0 && std::abs(a.depth[u] - b.depth[u]) < 0.05) {
      EXPECT_NEAR(a.depth[u], b.depth[u], 1e-3) << u;
      ++compared;
    }
  EXPECT_GT(compared, a.pixels() / 2);
}

}  // namespace
}  // namespace viscon::physics
