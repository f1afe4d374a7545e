#include "viscon/viz/plan_drawing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "drawing_geometry.h"
#include "viscon/common/error.h"

namespace viscon {

void drawPreimages(Canvas& canvas, const std::vector<PreimageDrawing>& preimages,
                   const ScenePalette& palette) {
  for (const PreimageDrawing& p : preimages) {
    if (p.region.empty()) continue;
    const std::size_t k = std::size_t(std::max(1, p.step) - 1);
    const Color fill = palette.preimage(k);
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
    TextStyle t;
    t.size = 10;
    t.bold = true;
    t.anchor = TextAnchor::kCentre;
    t.color = Color{0.6 * fill.r, 0.6 * fill.g, 0.6 * fill.b, 1.0};
    canvas.text(detail::labelPoint(largest->outer().vertices()), label, t);
  }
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
