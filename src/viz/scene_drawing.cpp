#include "viscon/viz/scene_drawing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>

#include "drawing_geometry.h"
#include "viscon/camera/camera2d.h"
#include "viscon/common/error.h"
#include "viscon/geometry/minkowski.h"
#include "viscon/geometry/polygon_set.h"
#include "viscon/surfaces/point_surface2d.h"

namespace viscon {

namespace {

constexpr double kLabelSize = 10;

std::optional<Camera2D> sceneCamera(const Scene& scene) {
  if (!scene.camera) return std::nullopt;
  const SceneCamera& c = *scene.camera;
  return Camera2D::fromCentre(c.center, c.look, c.focal_length,
                              LineSensor::fromSize(c.width, c.pixels));
}

Box boundsBox(const Scene& scene) {
  const SceneBounds& b = scene.bounds;
  return Box(Vec2(b.xmin, b.ymin), Vec2(b.xmax, b.ymax), "scene bounds");
}

std::vector<Vec2> rectangle(const Box& b) {
  return {b.lo(), Vec2(b.hi().x(), b.lo().y()), b.hi(), Vec2(b.lo().x(), b.hi().y())};
}

// A label `gap_pt` points from `at` in the page direction `page_dir` (unit, y down).
void labelToward(Canvas& canvas, const Vec2& at, const Vec2& page_dir, double gap_pt,
                 const std::string& text, TextStyle style, const std::string& sub = "") {
  style.anchor = detail::anchorToward(page_dir);
  style.dx = gap_pt * page_dir.x();
  style.dy = gap_pt * page_dir.y();
  canvas.text(at, text, style, sub);
}

TextStyle labelStyle(const ScenePalette& palette, double size = kLabelSize) {
  TextStyle t;
  t.size = size;
  t.color = palette.text;
  return t;
}

void drawWorld(Canvas& canvas, const Scene& scene, const SceneDrawOptions& o,
               SceneDrawReport& report) {
  const ScenePalette& pal = o.palette;
  const Box bounds = boundsBox(scene);
  canvas.setLayer(layer::kBackground);
  canvas.polygon(
      std::vector<std::vector<Vec2>>{rectangle(canvas.transform().world()), rectangle(bounds)},
      Style::filled(pal.outside_bounds));
  canvas.polygon(rectangle(bounds), Style::stroked(pal.bounds, 1.0));
  canvas.addLegendEntry({"workspace bounds", Style::outlined(pal.background, pal.bounds, 1.0),
                         LegendSymbol::kSwatch});

  canvas.setLayer(layer::kObstacles);
  const Style obstacle = Style::outlined(pal.obstacle_fill, pal.obstacle_stroke, 1.0);
  for (const SceneObstacle& ob : scene.obstacles) {
    canvas.polygon(ob.polygon, obstacle);
    ++report.obstacles;
  }
  if (!scene.obstacles.empty())
    canvas.addLegendEntry({"obstacle", obstacle, LegendSymbol::kSwatch});
  if (o.labels) {
    canvas.setLayer(layer::kLabels);
    TextStyle t = labelStyle(pal, 9);
    t.anchor = TextAnchor::kCentre;
    t.italic = true;
    t.halo = 0;
    t.color = Color::hex(0x343a40);
    for (const SceneObstacle& ob : scene.obstacles)
      canvas.text(detail::labelPoint(ob.polygon), ob.name, t);
  }
}

void drawCSpace(Canvas& canvas, const Scene& scene, const SceneDrawOptions& o,
                SceneDrawReport& report) {
  const ScenePalette& pal = o.palette;
  try {
    std::vector<Polygon> obstacles;
    for (const SceneObstacle& ob : scene.obstacles)
      obstacles.emplace_back(ob.polygon, "obstacle '" + ob.name + "'");
    std::optional<Polygon> robot;
    if (!scene.robot.isPoint()) robot.emplace(scene.robot.shape, "robot shape");
    const PolygonSet cobstacles =
        cObstacleUnion(obstacles, robot).intersection(PolygonSet(boundsBox(scene)));
    // Over the obstacles, translucent: the grown part shows where the robot cannot go.
    canvas.setLayer(layer::kObstacles + 1);
    const Style style =
        Style::outlined(pal.cobstacle_fill, pal.cobstacle_stroke, 1.0).dashed({4, 2});
    for (const PolygonWithHoles& piece : cobstacles.polygons()) {
      canvas.polygon(piece, style);
      ++report.cobstacles;
    }
    canvas.addLegendEntry({robot ? "C-obstacle O \u2295 (\u2212R)" : "C-obstacle (= obstacle)",
                           style, LegendSymbol::kSwatch});
  } catch (const std::exception& e) {
    report.notes.push_back(std::string("C-space not drawn: ") + e.what());
  }
}

void drawCamera(Canvas& canvas, const Scene& scene, const Camera2D& cam, const SceneDrawOptions& o,
                SceneDrawReport& report) {
  const ScenePalette& pal = o.palette;
  const Box bounds = boundsBox(scene);
  const Box& view = canvas.transform().world();
  const Vec2 c = cam.centre();
  const auto [xi_lo, xi_hi] = cam.sensorLimits();
  const Vec2 d_lo = cam.rayDirection(xi_lo), d_hi = cam.rayDirection(xi_hi);

  // The field of view: the wedge between the rays through the sensor's ends, in the bounds.
  const double reach = 4 * ((view.hi() - view.lo()).norm() + (c - view.lo()).norm());
  const std::vector<Vec2> wedge =
      detail::clipConvex({c, c + reach * d_lo, c + reach * d_hi}, bounds);
  canvas.setLayer(layer::kBackground + 1);
  const Style fov = Style::filled(pal.fov_fill);
  if (!wedge.empty()) canvas.polygon(wedge, fov);
  const Style ray = Style::stroked(pal.fov_stroke, 0.9).dashed({5, 3});
  for (const Vec2& d : {d_lo, d_hi}) {
    const auto span = detail::clipRay(c, d, bounds);
    const auto span_view = detail::clipRay(c, d, view);
    const double t1 = span ? span->second : (span_view ? span_view->second : 0.0);
    if (t1 > 0) canvas.line(c, c + t1 * d, ray);
  }
  canvas.addLegendEntry(
      {"field of view", Style{pal.fov_stroke, pal.fov_fill, 0.9, {5, 3}}, LegendSymbol::kSwatch});

  canvas.setLayer(layer::kMarkers);
  const Style sensor = Style::stroked(pal.camera, 3.0);
  canvas.line(cam.imagePoint(xi_lo), cam.imagePoint(xi_hi), sensor);
  canvas.dot(c, 3.2, Style::filled(pal.camera));
  canvas.addLegendEntry({"camera centre c", Style::filled(pal.camera), LegendSymbol::kDot});
  canvas.addLegendEntry({"image line (sensor)", sensor, LegendSymbol::kLine});
  if (o.labels) {
    canvas.setLayer(layer::kLabels);
    // Behind the camera, away from everything it looks at.
    const Vec2 back = canvas.transform().toPageVector(cam.axisK());
    labelToward(canvas, c, back.normalized(), 7, "camera", labelStyle(pal));
  }
  report.camera = true;
}

void drawSurfaces(Canvas& canvas, const Scene& scene, const Camera2D& cam,
                  const SceneDrawOptions& o, SceneDrawReport& report) {
  const ScenePalette& pal = o.palette;
  const double visual_px = scene.uncertainty.visual_px;
  Vec2 mean = Vec2::Zero();
  for (const SceneFeature& f : scene.features) mean += f.point;
  if (!scene.features.empty()) mean /= double(scene.features.size());
  const bool cspace_copy = o.cspace && scene.robot.point.norm() > 0;

  for (std::size_t i = 0; i < scene.features.size(); ++i) {
    const SceneFeature& f = scene.features[i];
    std::optional<PointSurface2D> built;
    try {
      built.emplace(cam, f.point, SurfaceOptions{0.0, 1.0, f.name});
    } catch (const InputError& e) {
      // A scene read from a file never gets here (the reader rejects features behind the
      // camera); a scene built in code may.
      report.notes.push_back(std::string("visual surface not drawn: ") + e.what());
      continue;
    }
    const PointSurface2D& surface = *built;
    const bool in_view = surface.inFieldOfView();
    const Color hue = in_view ? pal.surface(i) : pal.out_of_view;
    canvas.setLayer(layer::kSurfaces);
    const std::vector<Vec2> band = surface.bandPolygon(visual_px);
    canvas.polygon(band, Style::filled(hue.withAlpha(pal.band_alpha)));
    Style line = Style::stroked(hue, 1.3).rounded();
    if (!in_view) line = line.dashed({3, 3});
    canvas.line(surface.point(0.0), surface.point(1.0), line);
    canvas.setLayer(layer::kMarkers);
    canvas.dot(surface.feature(), 2.6, Style::filled(hue));
    canvas.dot(surface.imagePoint(), 1.6, Style::filled(hue));
    if (cspace_copy) {
      const PointSurface2D cs = surface.configurationSpace(scene.robot.point);
      canvas.setLayer(layer::kSurfaces);
      canvas.line(cs.point(0.0), cs.point(1.0), Style::stroked(hue, 1.0).dashed({2, 2}));
    }
    ++report.surfaces;
    if (in_view) ++report.surfaces_in_view;
    if (o.labels) {
      // Beside the feature, on the side of its ray away from the other features.
      const Vec2 toward_camera =
          canvas.transform().toPageVector(surface.generatingLine().direction).normalized();
      Vec2 side(-toward_camera.y(), toward_camera.x());
      const Vec2 away = canvas.transform().toPageVector(f.point - mean);
      if (side.dot(away) < 0 || (away.norm() == 0 && side.x() > 0)) side = -side;
      TextStyle t = labelStyle(pal);
      t.bold = true;
      t.color = hue;
      canvas.setLayer(layer::kLabels);
      labelToward(canvas, f.point, (side + 0.35 * toward_camera).normalized(), 7,
                  in_view ? f.name : f.name + " (out of view)", t);
    }
  }
  if (!scene.features.empty()) {
    canvas.addLegendEntry({"visual surface S (feature \u2192 image)",
                           Style::stroked(pal.surface(0), 1.3), LegendSymbol::kLine});
    char buf[64];
    std::snprintf(buf, sizeof buf, "resolution band \u00b1%g px", visual_px);
    canvas.addLegendEntry(
        {buf, Style::filled(pal.surface(0).withAlpha(pal.band_alpha)), LegendSymbol::kSwatch});
  }
  if (report.surfaces_in_view < report.surfaces)
    canvas.addLegendEntry({"surface out of view",
                           Style::stroked(pal.out_of_view, 1.3).dashed({3, 3}),
                           LegendSymbol::kLine});
  if (cspace_copy)
    canvas.addLegendEntry({"surface in C-space (shifted by \u2212point)",
                           Style::stroked(pal.surface(0), 1.0).dashed({2, 2}),
                           LegendSymbol::kLine});
}

void drawStartAndGoal(Canvas& canvas, const Scene& scene, const SceneDrawOptions& o) {
  const ScenePalette& pal = o.palette;
  const SceneUncertainty& u = scene.uncertainty;
  const PageTransform& tf = canvas.transform();

  if (!scene.robot.isPoint()) {
    canvas.setLayer(layer::kMarkers);
    std::vector<Vec2> shape = scene.robot.shape;
    for (Vec2& v : shape) v += u.start_center;
    const Style robot = Style::outlined(pal.robot_fill, pal.robot_stroke, 1.0);
    canvas.polygon(shape, robot);
    canvas.dot(u.start_center + scene.robot.point, 2.2, Style::filled(pal.robot_stroke));
    canvas.addLegendEntry({"robot at the start (dot: its point)", robot, LegendSymbol::kSwatch});
  }

  canvas.setLayer(layer::kMarkers);
  const Style ball = Style::outlined(pal.start_fill, pal.start_stroke, 1.2);
  canvas.circle(u.start_center, u.start_radius, ball);
  canvas.dot(u.start_center, 1.8, Style::filled(pal.start_stroke));
  canvas.addLegendEntry({"start ball c*init, radius \u03c1", ball, LegendSymbol::kSwatch});

  const SceneGoal& g = scene.goal;
  Vec2 goal_label_at;
  Vec2 goal_label_dir(0, -1);
  if (g.kind == SceneGoal::Kind::kEdge) {
    const Style edge = Style::stroked(pal.goal, 3.2).rounded();
    canvas.line(g.from, g.to, edge);
    canvas.addLegendEntry({"goal edge G", edge, LegendSymbol::kLine});
    goal_label_at = 0.5 * (g.from + g.to);
    // On the side of the edge that is not inside an obstacle.
    const Vec2 t = (g.to - g.from).normalized();
    Vec2 n(-t.y(), t.x());
    const double probe = 4.0 / tf.scale();
    const auto blocked = [&](const Vec2& p) {
      return std::any_of(
          scene.obstacles.begin(), scene.obstacles.end(),
          [&](const SceneObstacle& ob) { return detail::insidePolygon(p, ob.polygon); });
    };
    if (blocked(goal_label_at + probe * n) && !blocked(goal_label_at - probe * n)) n = -n;
    goal_label_dir = tf.toPageVector(n).normalized();
  } else {
    const Style region = Style::outlined(pal.goal_fill, pal.goal, 1.4);
    canvas.polygon(g.region, region);
    canvas.addLegendEntry({"goal region G", region, LegendSymbol::kSwatch});
    goal_label_at = detail::labelPoint(g.region);
  }

  if (o.labels) {
    canvas.setLayer(layer::kLabels);
    TextStyle t = labelStyle(pal, 11);
    t.bold = true;
    t.color = pal.goal;
    if (g.kind == SceneGoal::Kind::kEdge) {
      labelToward(canvas, goal_label_at, goal_label_dir, 5, "G", t);
    } else {
      t.anchor = TextAnchor::kCentre;
      canvas.text(goal_label_at, "G", t);
    }
    TextStyle s = labelStyle(pal, 11);
    s.color = pal.start_stroke;
    s.bold = true;
    labelToward(canvas, u.start_center, Vec2(1, 0), tf.toPageLength(u.start_radius) + 4, "c*", s,
                "init");
  }
}

}  // namespace

Box sceneViewBox(const Scene& scene) {
  Box b = boundsBox(scene);
  Vec2 lo = b.lo(), hi = b.hi();
  if (const std::optional<Camera2D> cam = sceneCamera(scene)) {
    const auto [xi_lo, xi_hi] = cam->sensorLimits();
    for (const Vec2& p : {cam->centre(), cam->imagePoint(xi_lo), cam->imagePoint(xi_hi)}) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const double pad = 0.03 * std::max(hi.x() - lo.x(), hi.y() - lo.y());
  return Box(lo - Vec2(pad, pad), hi + Vec2(pad, pad), "scene view box");
}

Canvas makeSceneCanvas(const Scene& scene, const SceneDrawOptions& options) {
  Margins m;
  m.left = 18;
  m.right = options.legend ? 210 : 18;
  m.top = options.title ? 34 : 18;
  m.bottom = 34;
  Canvas canvas(PageTransform::fitWidth(sceneViewBox(scene), options.page_width, m));
  if (options.title) canvas.setTitle(scene.name.empty() ? scene.source : scene.name);
  canvas.setLegendVisible(options.legend);
  return canvas;
}

SceneDrawReport drawScene(Canvas& canvas, const Scene& scene, const SceneDrawOptions& options) {
  SceneDrawReport report;
  drawWorld(canvas, scene, options, report);
  if (options.cspace) drawCSpace(canvas, scene, options, report);
  if (const std::optional<Camera2D> cam = sceneCamera(scene)) {
    drawCamera(canvas, scene, *cam, options, report);
    drawSurfaces(canvas, scene, *cam, options, report);
  } else if (!scene.features.empty()) {
    report.notes.push_back("visual surfaces not drawn: the scene has no camera");
  }
  drawStartAndGoal(canvas, scene, options);
  return report;
}

Canvas renderScene(const Scene& scene, const SceneDrawOptions& options, SceneDrawReport* report) {
  Canvas canvas = makeSceneCanvas(scene, options);
  const SceneDrawReport r = drawScene(canvas, scene, options);
  if (report) *report = r;
  return canvas;
}

}  // namespace viscon
