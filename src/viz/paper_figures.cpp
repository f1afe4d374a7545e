#include "viscon/viz/paper_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "drawing_geometry.h"
#include "viscon/common/error.h"
#include "viscon/surfaces/visual_surface.h"
#include "viscon/viz/page_transform.h"
#include "viscon/viz/plan_drawing.h"

namespace viscon {

namespace {

TextStyle label(const Color& color, double size = 10, TextAnchor anchor = TextAnchor::kLeft) {
  TextStyle t;
  t.size = size;
  t.color = color;
  t.anchor = anchor;
  return t;
}

// The box around `points`, grown by `pad` of its larger side on each side.
Box paddedBox(const std::vector<Vec2>& points, double pad) {
  Vec2 lo = points.front(), hi = points.front();
  for (const Vec2& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double m = pad * std::max(hi.x() - lo.x(), hi.y() - lo.y());
  return Box(lo - Vec2(m, m), hi + Vec2(m, m), "figure box");
}

}  // namespace

// ---- Fig. 1 -------------------------------------------------------------------------------

RuledSurfaceScene paperFigure1Scene() {
  const std::array<Vec3, 8> b{{{-0.30, -0.15, 0.0},
                               {0.35, -0.10, 0.0},
                               {0.35, 0.30, 0.0},
                               {-0.30, 0.25, 0.0},
                               {-0.30, -0.15, 0.30},
                               {0.35, -0.10, 0.30},
                               {0.35, 0.30, 0.30},
                               {-0.30, 0.25, 0.30}}};
  std::vector<std::array<Vec3, 2>> context;
  for (auto [u, v] : std::array<std::pair<int, int>, 11>{{{0, 1},
                                                          {1, 2},
                                                          {2, 3},
                                                          {3, 0},
                                                          {5, 6},
                                                          {6, 7},
                                                          {7, 4},
                                                          {0, 4},
                                                          {1, 5},
                                                          {2, 6},
                                                          {3, 7}}})
    context.push_back({b[u], b[v]});
  return RuledSurfaceScene{
      Camera::lookAt(Vec3(0.9, -1.6, 1.3), Vec3(0.0, 0.0, 0.15), Vec3::UnitZ(), 0.8,
                     Sensor::fromSize(0.55, 0.41, 640, 480)),
      b[4],
      b[5],
      context,
      Camera::lookAt(Vec3(3.0, -0.2, 2.6), Vec3(0.3, -0.75, 0.65), Vec3::UnitZ(), 0.042,
                     Sensor::fromSize(0.036, 0.027, 960, 720)),
      11,
      5};
}

Canvas drawRuledSurface(const RuledSurfaceScene& s, RuledSurfaceCheck* check, double page_width) {
  if (s.generating_lines < 2 || s.check_grid < 2)
    throw InputError("ruled surface figure: generating_lines and check_grid must be >= 2");
  const Camera& cam = s.camera;
  const VisualSurface surface(cam, SegmentFeature(s.edge_from, s.edge_to),
                              SurfaceOptions{0.0, 1.0, "edge X(tau)"});
  // Seen through the viewer: image-plane coordinates (X'_I, X'_J), J up as the page's y.
  const auto P = [&](const Vec3& X) {
    const ImageCoords im = s.viewer.projectOrThrow(X, "Fig. 1 point");
    return Vec2(im.xi, im.xj);
  };

  // The check of eq. (2): S(τ, λ) lies on the projection ray of X(τ).
  RuledSurfaceCheck result;
  std::vector<Vec3> samples;
  for (int i = 0; i < s.check_grid; ++i) {
    const double tau = double(i) / (s.check_grid - 1);
    const Vec2 target = *cam.projectToPixel(surface.featurePoint(tau));
    for (int j = 0; j < s.check_grid; ++j) {
      const double lambda = double(j) / (s.check_grid - 1);
      const Vec3 x = surface.point(tau, lambda);
      const std::optional<Vec2> px = cam.projectToPixel(x);
      const double d = px ? (*px - target).norm() : std::numeric_limits<double>::infinity();
      result.max_deviation_px = std::max(result.max_deviation_px, d);
      ++result.samples;
      samples.push_back(x);
    }
  }
  if (check) *check = result;

  // The camera's sensor rectangle on its image plane, in the world.
  const double hw = cam.sensor().width() / 2, hh = cam.sensor().height() / 2;
  std::vector<Vec3> plane;
  for (const Vec2& corner : {Vec2(-hw, -hh), Vec2(hw, -hh), Vec2(hw, hh), Vec2(-hw, hh)})
    plane.push_back(cam.imagePoint(ImageCoords{corner.x(), corner.y(), 1.0}));

  std::vector<Vec2> extent;
  for (const auto& e : s.context)
    for (const Vec3& x : e) extent.push_back(P(x));
  for (const Vec3& x : plane) extent.push_back(P(x));
  extent.push_back(P(cam.centre()));
  for (const Vec3& x :
       {surface.point(0, 0), surface.point(1, 0), surface.point(0, 1), surface.point(1, 1)})
    extent.push_back(P(x));

  Margins m;
  m.left = 18;
  m.right = 190;
  m.top = 34;
  m.bottom = 22;
  Canvas canvas(PageTransform::fitWidth(paddedBox(extent, 0.04), page_width, m));
  canvas.setTitle(
      "Fig. 1: ruled surface S(\u03c4, \u03bb) = X(\u03c4) + \u03bb (X\u2032(\u03c4) \u2212 "
      "X(\u03c4))");
  canvas.setScaleBar(false);

  const Color grey = Color::hex(0x6c757d), plane_blue = Color::hex(0x457b9d),
              surf = Color::hex(0xe07a10), edge_red = Color::hex(0xc0392b),
              image_blue = Color::hex(0x1f5fa0), ink = Color::hex(0x212529);

  canvas.setLayer(layer::kObstacles);
  const Style block = Style::stroked(grey, 1.1).rounded();
  for (const auto& e : s.context) canvas.line(P(e[0]), P(e[1]), block);
  canvas.addLegendEntry({"object (block)", block, LegendSymbol::kLine});

  canvas.setLayer(layer::kRegions);
  std::vector<Vec2> plane2;
  for (const Vec3& x : plane) plane2.push_back(P(x));
  const Style image_plane = Style::outlined(Color::hex(0x9ec5e8, 0.35), plane_blue, 0.9);
  canvas.polygon(plane2, image_plane);
  canvas.addLegendEntry({"image plane (sensor)", image_plane, LegendSymbol::kSwatch});

  canvas.setLayer(layer::kSurfaces);
  const Style ruled = Style::outlined(surf.withAlpha(0.28), surf.withAlpha(0.8), 0.6);
  canvas.polygon(std::vector<Vec2>{P(surface.point(0, 0)), P(surface.point(1, 0)),
                                   P(surface.point(1, 1)), P(surface.point(0, 1))},
                 ruled);
  canvas.addLegendEntry({"visual constraint surface S", ruled, LegendSymbol::kSwatch});
  const Style generator = Style::stroked(surf.withAlpha(0.9), 0.7);
  for (int i = 0; i < s.generating_lines; ++i) {
    const double tau = double(i) / (s.generating_lines - 1);
    canvas.line(P(surface.point(tau, 0)), P(surface.point(tau, 1)), generator);
  }
  canvas.addLegendEntry({"generating lines (fixed \u03c4)", generator, LegendSymbol::kLine});

  canvas.setLayer(layer::kMotion);
  const Style ray = Style::stroked(ink.withAlpha(0.7), 0.8).dashed({4, 3});
  for (double tau : {0.0, 1.0}) canvas.line(P(surface.point(tau, 1)), P(cam.centre()), ray);
  canvas.addLegendEntry({"projection rays to c", ray, LegendSymbol::kLine});

  canvas.setLayer(layer::kMarkers);
  const Style edge = Style::stroked(edge_red, 3.0).rounded();
  const Style image = Style::stroked(image_blue, 2.6).rounded();
  canvas.line(P(s.edge_from), P(s.edge_to), edge);
  canvas.line(P(surface.point(0, 1)), P(surface.point(1, 1)), image);
  for (const Vec3& x : samples) canvas.dot(P(x), 2.2, Style::filled(ink));
  canvas.dot(P(cam.centre()), 3.5, Style::filled(Color::hex(0x1d3557)));
  canvas.addLegendEntry({"edge X(\u03c4)", edge, LegendSymbol::kLine});
  canvas.addLegendEntry({"image X\u2032(\u03c4)", image, LegendSymbol::kLine});
  char buf[96];
  std::snprintf(buf, sizeof buf, "samples S(\u03c4, \u03bb), %d \u00d7 %d", s.check_grid,
                s.check_grid);
  canvas.addLegendEntry({buf, Style::filled(ink), LegendSymbol::kDot});
  canvas.addLegendEntry(
      {"centre of projection c", Style::filled(Color::hex(0x1d3557)), LegendSymbol::kDot});

  canvas.setLayer(layer::kLabels);
  TextStyle t = label(ink, 10, TextAnchor::kLeft);
  t.dx = 7;
  t.dy = -4;
  canvas.text(P(cam.centre()), "c", t);
  canvas.text(P(surface.point(0.5, 0)), "X(\u03c4)", [&] {
    TextStyle e = label(edge_red, 11, TextAnchor::kBelow);
    e.dy = 6;
    return e;
  }());
  canvas.text(P(surface.point(0.0, 1)), "X\u2032(\u03c4)", [&] {
    TextStyle e = label(image_blue, 11, TextAnchor::kRight);
    e.dx = -6;
    return e;
  }());
  canvas.text(P(surface.point(0.55, 0.45)), "S(\u03c4, \u03bb)",
              label(Color::hex(0xa05a00), 11, TextAnchor::kCentre));
  return canvas;
}

// ---- Fig. 2 -------------------------------------------------------------------------------

CorrectionScene paperFigure2Scene() {
  return CorrectionScene{
      Camera2D::fromCentre(Vec2(0.0, 1.2), Vec2(0.0, -1.0), 0.35, LineSensor::fromSize(0.5, 512)),
      Vec2(0.34, 0.25), Vec2(0.02, 0.25), 1.0};
}

Canvas drawCorrection(const CorrectionScene& s, CorrectionCheck* check, double page_width) {
  const Camera2D& cam = s.camera;
  const ImageCoords actual = cam.projectOrThrow(s.point, "P\u0302");
  const ImageCoords desired = cam.projectOrThrow(s.desired, "desired point");
  CorrectionCheck c;
  c.actual_xi = actual.xi;
  c.desired_xi = desired.xi;
  c.image_error = desired.xi - actual.xi;
  c.xk = actual.xk;
  c.correction = cam.correction(actual, c.image_error, s.gain);
  c.residual = cam.projectOrThrow(s.point + c.correction, "corrected P\u0302").xi - desired.xi;
  if (check) *check = c;

  const Vec2 centre = cam.centre();
  const Vec2 p_img = cam.imagePoint(actual.xi), d_img = cam.imagePoint(desired.xi);
  const auto [lo, hi] = cam.sensorLimits();
  const Vec2 s_lo = cam.imagePoint(lo), s_hi = cam.imagePoint(hi);
  const Vec2 corrected = s.point + c.correction;
  // Where the desired ray reaches the depth of P̂ and a little beyond, for the drawing.
  const double depth = cam.depth(s.point);
  const Vec2 far_actual = cam.unprojectAtDepth(actual.xi, 1.25 * depth);
  const Vec2 far_desired = cam.unprojectAtDepth(desired.xi, 1.25 * depth);
  const Vec2 table_a = cam.unprojectAtDepth(lo, 1.25 * depth),
             table_b = cam.unprojectAtDepth(hi, 1.25 * depth);

  Margins m;
  m.left = 18;
  m.right = 230;
  m.top = 34;
  m.bottom = 34;
  Canvas canvas(PageTransform::fitWidth(
      paddedBox({centre, s_lo, s_hi, far_actual, far_desired, table_a, table_b, s.point}, 0.06),
      page_width, m));
  canvas.setTitle("Fig. 2: image displacement \u1e57\u2032 and world correction \u1e57");

  const Color cam_c = Color::hex(0x1d3557), ink = Color::hex(0x212529),
              actual_c = Color::hex(0xc0392b), desired_c = Color::hex(0x2b9348),
              corr_c = Color::hex(0xd35400);

  canvas.setLayer(layer::kBackground + 1);
  canvas.polygon(std::vector<Vec2>{centre, table_a, table_b},
                 Style::filled(Color::hex(0xa8c5e6, 0.18)));
  canvas.addLegendEntry(
      {"field of view", Style::filled(Color::hex(0xa8c5e6, 0.4)), LegendSymbol::kSwatch});

  canvas.setLayer(layer::kSurfaces);
  const Style ray_a = Style::stroked(actual_c.withAlpha(0.8), 0.9).dashed({4, 3});
  const Style ray_d = Style::stroked(desired_c.withAlpha(0.9), 0.9).dashed({4, 3});
  canvas.line(centre, far_actual, ray_a);
  canvas.line(centre, far_desired, ray_d);
  canvas.addLegendEntry({"projection ray of P\u0302", ray_a, LegendSymbol::kLine});
  canvas.addLegendEntry({"desired projection ray", ray_d, LegendSymbol::kLine});

  canvas.setLayer(layer::kMarkers);
  const Style sensor = Style::stroked(cam_c, 3.0);
  canvas.line(s_lo, s_hi, sensor);
  canvas.dot(centre, 3.4, Style::filled(cam_c));
  canvas.addLegendEntry({"image line (sensor)", sensor, LegendSymbol::kLine});
  canvas.addLegendEntry({"centre of projection c", Style::filled(cam_c), LegendSymbol::kDot});

  // Just beside the image line, on the camera's side, so the sensor does not hide it.
  canvas.setLayer(layer::kMarkers + 1);
  const Style disp = Style::stroked(Color::hex(0x7b2cbf), 1.8);
  const Vec2 lift = (7.0 / canvas.transform().scale()) * cam.axisK();
  canvas.arrow(p_img + lift, d_img + lift, disp, 7);
  canvas.setLayer(layer::kMotion);
  canvas.addLegendEntry({"image displacement \u1e57\u2032", disp, LegendSymbol::kLine});
  const Style corr = Style::stroked(corr_c, 2.2);
  canvas.arrow(s.point, corrected, corr, 8);
  canvas.addLegendEntry(
      {"world correction \u1e57 = J\u1d65\u207b\u00b9 \u1e57\u2032", corr, LegendSymbol::kLine});

  canvas.setLayer(layer::kMarkers + 1);
  canvas.dot(s.point, 3.6, Style::filled(actual_c));
  canvas.dot(corrected, 3.6, Style::outlined(Color::hex(0xffffff), desired_c, 1.4));
  canvas.dot(p_img, 2.6, Style::filled(actual_c));
  canvas.dot(d_img, 2.6, Style::filled(desired_c));
  canvas.addLegendEntry(
      {"P\u0302 and its image p\u2032", Style::filled(actual_c), LegendSymbol::kDot});
  canvas.addLegendEntry(
      {"desired image, corrected P\u0302", Style::filled(desired_c), LegendSymbol::kDot});

  canvas.setLayer(layer::kLabels);
  TextStyle t = label(ink, 10, TextAnchor::kAbove);
  t.dy = -11;
  canvas.text(p_img, "p\u2032", [&] {
    TextStyle u = t;
    u.color = actual_c;
    return u;
  }());
  canvas.text(d_img, "p\u0302\u2032", [&] {
    TextStyle u = t;
    u.color = desired_c;
    return u;
  }());
  TextStyle b = label(ink, 10, TextAnchor::kBelow);
  b.dy = 7;
  canvas.text(s.point, "P\u0302", [&] {
    TextStyle u = b;
    u.color = actual_c;
    return u;
  }());
  canvas.text(0.5 * (s.point + corrected), "\u1e57", [&] {
    TextStyle u = label(corr_c, 11, TextAnchor::kAbove);
    u.dy = -5;
    return u;
  }());
  TextStyle cl = label(cam_c, 10, TextAnchor::kAbove);
  cl.dy = -6;
  canvas.text(centre, "c", cl);
  char buf[128];
  std::snprintf(buf, sizeof buf,
                "\u1e57\u2032 = %.2f mm on the image, X\u2032\u2096 = %.3f, \u1e57 = %.1f mm",
                1e3 * c.image_error, c.xk, 1e3 * c.correction.norm());
  TextStyle note = label(ink, 9, TextAnchor::kLeft);
  note.halo = 0;
  canvas.text(canvas.transform().world().lo() + Vec2(0.02 * canvas.transform().world().width(),
                                                     0.04 * canvas.transform().world().height()),
              buf, note);
  return canvas;
}

// ---- Fig. 4 -------------------------------------------------------------------------------

void drawVisionForcePreimage(Canvas& canvas, const Scene& scene, const VisionForcePreimage& vf,
                             bool with, const ScenePalette& palette) {
  const Color hue = with ? Color::hex(0xf4a261) : Color::hex(0x4895ef);
  const PolygonSet& area = with ? vf.area_with : vf.area_without;
  const std::vector<Segment>& edges = with ? vf.edges_with : vf.edges_without;
  canvas.setLayer(layer::kRegions);
  const Style region = Style::outlined(hue.withAlpha(0.32), hue, 0.9);
  const std::vector<PolygonWithHoles> pieces = area.polygons();
  const PolygonWithHoles* largest = nullptr;
  for (const PolygonWithHoles& p : pieces) {
    canvas.polygon(p, region);
    if (!largest || p.area() > largest->area()) largest = &p;
  }
  canvas.addLegendEntry({with ? "preimage P with vision + force" : "preimage P (compliant move)",
                         region, LegendSymbol::kSwatch});
  canvas.setLayer(layer::kSurfaces + 1);
  const Style edge = Style::stroked(hue.withAlpha(0.95), 4.5).rounded();
  for (const Segment& s : edges) canvas.line(s.a, s.b, edge);
  canvas.addLegendEntry(
      {with ? "edges converging on G (in view)" : "edges reaching G", edge, LegendSymbol::kLine});
  if (largest) {
    canvas.setLayer(layer::kLabels);
    TextStyle t;
    t.size = 11;
    t.bold = true;
    t.anchor = TextAnchor::kCentre;
    t.color = Color{0.55 * hue.r, 0.55 * hue.g, 0.55 * hue.b, 1.0};
    canvas.text(detail::labelPoint(largest->outer().vertices()), "P", t);
  }
  if (vf.velocity.norm() > 0) {
    VelocityConeDrawing cone;
    cone.apex = scene.uncertainty.start_center;
    cone.velocity = vf.velocity;
    cone.half_angle = scene.uncertainty.control_cone_deg * std::numbers::pi / 180.0;
    cone.length = 0.08 * std::max(scene.bounds.width(), scene.bounds.height());
    cone.label = "v*";
    drawVelocityCones(canvas, {cone}, palette);
  }
}

}  // namespace viscon
