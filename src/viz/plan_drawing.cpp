#include "viscon/viz/plan_drawing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "drawing_geometry.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {

TextStyle stepLabelStyle(const Color& fill) {
  TextStyle t;
  t.size = 10;
  t.bold = true;
  t.anchor = TextAnchor::kCentre;
  t.color = Color{0.6 * fill.r, 0.6 * fill.g, 0.6 * fill.b, 1.0};
  return t;
}

// The longest of `segments` (non-empty).
const std::pair<Vec2, Vec2>& longest(const std::vector<std::pair<Vec2, Vec2>>& segments) {
  return *std::max_element(segments.begin(), segments.end(), [](const auto& a, const auto& b) {
    return (a.second - a.first).squaredNorm() < (b.second - b.first).squaredNorm();
  });
}

// Draws the one-dimensional part of a preimage; labels it when `label` is not empty.
void drawPreimageSegments(Canvas& canvas, const PreimageDrawing& p, const Color& fill,
                          const std::string& label) {
  if (p.segments.empty()) return;
  const Color solid = fill.withAlpha(0.85);
  const Style stroke = Style::stroked(solid, 4.0).rounded();
  canvas.setLayer(layer::kSurfaces + 1);
  for (const auto& [a, b] : p.segments) canvas.line(a, b, stroke);
  std::string legend = "1-D preimage of step ";
  legend.append(std::to_string(p.step));
  canvas.addLegendEntry({legend, stroke, LegendSymbol::kLine});
  if (label.empty()) return;
  const auto& [a, b] = longest(p.segments);
  TextStyle t = stepLabelStyle(fill);
  const Vec2 along = canvas.transform().toPageVector(b - a);
  const Vec2 side = along.norm() > 0 ? Vec2(-along.y(), along.x()).normalized() : Vec2(0, -1);
  t.anchor = detail::anchorToward(side);
  t.dx = 6 * side.x();
  t.dy = 6 * side.y();
  canvas.setLayer(layer::kLabels);
  canvas.text(0.5 * (a + b), label, t);
}

}  // namespace

void drawPreimages(Canvas& canvas, const std::vector<PreimageDrawing>& preimages,
                   const ScenePalette& palette) {
  for (const PreimageDrawing& p : preimages) {
    const std::size_t k = std::size_t(std::max(1, p.step) - 1);
    const Color fill = palette.preimage(k);
    const std::string step_text = std::to_string(p.step);
    std::string name = p.label;
    if (name.empty()) name.append("P").append(step_text);
    drawPreimageSegments(canvas, p, fill, p.region.empty() ? name : std::string());
    if (p.region.empty()) continue;
    const Style style = Style::outlined(fill, fill.withAlpha(0.9), 0.8);
    canvas.setLayer(layer::kRegions);
    const PolygonWithHoles* largest = &p.region.front();
    for (const PolygonWithHoles& piece : p.region) {
      canvas.polygon(piece, style);
      if (piece.area() > largest->area()) largest = &piece;
    }
    // Appending (rather than "literal" + string) avoids a GCC 12 -Wrestrict false positive.
    const std::string step = std::to_string(p.step);
    std::string label = p.label;
    if (label.empty()) label.append("P").append(step);
    std::string legend = "preimage of step ";
    legend.append(step);
    canvas.addLegendEntry({legend, style, LegendSymbol::kSwatch});
    canvas.setLayer(layer::kLabels);
    canvas.text(detail::labelPoint(largest->outer().vertices()), label, stepLabelStyle(fill));
  }
}

void drawExpectedSets(Canvas& canvas, const std::vector<ExpectedSetDrawing>& sets,
                      const ScenePalette& palette) {
  const Style stroke = Style::stroked(palette.expected, 1.8).rounded();
  const Style outline = Style::stroked(palette.expected, 1.2).dashed({4, 2});
  const double tick = 3.0 / canvas.transform().scale();  // metres for 3 points
  bool any = false;
  for (const ExpectedSetDrawing& e : sets) {
    if (e.segments.empty() && e.region.empty()) continue;
    any = true;
    canvas.setLayer(layer::kMarkers - 1);
    Vec2 label_at = Vec2::Zero();
    Vec2 label_dir(0, -1);
    for (const auto& [a, b] : e.segments) {
      canvas.line(a, b, stroke);
      const Vec2 d = b - a;
      if (!(d.norm() > 0)) {
        canvas.dot(a, 2.0, Style::filled(palette.expected));
        continue;
      }
      const Vec2 n = Vec2(-d.y(), d.x()).normalized();
      for (const Vec2& end : {a, b}) canvas.line(end - tick * n, end + tick * n, stroke);
    }
    double best = -1;
    if (!e.segments.empty()) {
      const auto& [a, b] = longest(e.segments);
      // Off the middle, where the goal's label G sits when the set is the goal edge.
      label_at = a + 0.2 * (b - a);
      const Vec2 along = canvas.transform().toPageVector(b - a);
      if (along.norm() > 0) label_dir = Vec2(along.y(), -along.x()).normalized();
      best = (b - a).norm();
    }
    for (const PolygonWithHoles& piece : e.region) {
      canvas.polygon(piece, outline);
      if (best < 0) {
        label_at = detail::labelPoint(piece.outer().vertices());
        label_dir = Vec2::Zero();
        best = 0;
      }
    }
    TextStyle t;
    t.size = 8.5;
    t.color = palette.expected;
    t.anchor = label_dir.norm() > 0 ? detail::anchorToward(label_dir) : TextAnchor::kCentre;
    t.dx = 5 * label_dir.x();
    t.dy = 5 * label_dir.y();
    canvas.setLayer(layer::kLabels);
    std::string name = "E";
    name.append(std::to_string(e.step));
    canvas.text(label_at, name, t);
  }
  if (any) canvas.addLegendEntry({"expected set E of a step", stroke, LegendSymbol::kLine});
}

void drawVelocityCones(Canvas& canvas, const std::vector<VelocityConeDrawing>& cones,
                       const ScenePalette& palette) {
  const Style sector = Style::outlined(palette.cone_fill, palette.cone_stroke, 0.8);
  const Style axis = Style::stroked(palette.cone_stroke, 1.4);
  for (const VelocityConeDrawing& c : cones) {
    if (!(c.velocity.norm() > 0) || !std::isfinite(c.velocity.norm()))
      throw InputError("velocity cone: the commanded velocity must be finite and non-zero");
    if (!(c.half_angle >= 0 && c.half_angle < 0.5 * std::numbers::pi))
      throw InputError("velocity cone: the half-angle must be in [0, pi/2) radians");
    canvas.setLayer(layer::kMotion);
    canvas.cone(c.apex, c.velocity, c.half_angle, c.length, sector);
    const Vec2 tip = c.apex + c.length * c.velocity.normalized();
    canvas.arrow(c.apex, tip, axis, 7.0);
    if (!c.label.empty()) {
      canvas.setLayer(layer::kLabels);
      TextStyle t;
      t.size = 9;
      t.color = palette.cone_stroke;
      t.anchor = detail::anchorToward(canvas.transform().toPageVector(c.velocity).normalized());
      t.dx = 4 * (t.anchor == TextAnchor::kLeft) - 4 * (t.anchor == TextAnchor::kRight);
      t.dy = 4 * (t.anchor == TextAnchor::kBelow) - 4 * (t.anchor == TextAnchor::kAbove);
      canvas.text(tip, c.label, t);
    }
  }
  if (!cones.empty())
    canvas.addLegendEntry({"commanded velocity v* and cone \u03b8", sector, LegendSymbol::kSwatch});
}

void drawTrajectories(Canvas& canvas, const std::vector<TrajectoryDrawing>& trajectories,
                      const ScenePalette& palette) {
  int successes = 0, failures = 0;
  const double cross = 3.0 / canvas.transform().scale();  // metres for 3 points
  canvas.setLayer(layer::kMotion);
  for (const TrajectoryDrawing& t : trajectories) {
    if (t.points.size() < 2) continue;
    const Color color = t.success ? palette.success : palette.failure;
    canvas.polyline(t.points, Style::stroked(color.withAlpha(0.75), 0.9).rounded());
    const Vec2& end = t.points.back();
    if (t.success) {
      canvas.dot(end, 1.8, Style::filled(color));
      ++successes;
    } else {
      const Style x = Style::stroked(color, 1.3);
      canvas.line(end + Vec2(-cross, -cross), end + Vec2(cross, cross), x);
      canvas.line(end + Vec2(-cross, cross), end + Vec2(cross, -cross), x);
      ++failures;
    }
  }
  if (successes > 0)
    canvas.addLegendEntry(
        {"trajectory: success", Style::stroked(palette.success, 1.5), LegendSymbol::kLine});
  if (failures > 0)
    canvas.addLegendEntry(
        {"trajectory: failure", Style::stroked(palette.failure, 1.5), LegendSymbol::kLine});
}

}  // namespace viscon
