#include "viscon/viz/canvas.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "canvas_commands.h"
#include "viscon/common/error.h"
#include "viscon/viz/scale_bar.h"

namespace viscon {

using detail::CanvasCommand;

struct Canvas::Impl {
  detail::CanvasContent content;
  int layer = layer::kRegions;

  CanvasCommand& add(CanvasCommand::Kind kind, const Style& style) {
    CanvasCommand& c = content.commands.emplace_back();
    c.kind = kind;
    c.layer = layer;
    c.style = style;
    return c;
  }
  std::vector<Vec2> toPage(const std::vector<Vec2>& pts) const {
    std::vector<Vec2> out;
    out.reserve(pts.size());
    for (const Vec2& p : pts) out.push_back(content.transform.toPage(p));
    return out;
  }
};

namespace {

void writeFile(const std::string& path, const std::string& bytes, const char* what) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path + ": cannot open the " + what + " file for writing");
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.close();
  if (!out) throw InputError(path + ": error while writing the " + what + " file");
}

}  // namespace

Canvas::Canvas(const PageTransform& transform)
    : impl_(std::make_unique<Impl>(
          Impl{detail::CanvasContent{transform, {}, {}, true, {}, true, 0.0}, layer::kRegions})) {
  impl_->content.scale_bar_length = roundScaleLength(transform.world().width(), 0.1, 0.25);
}

Canvas::~Canvas() = default;
Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;

const PageTransform& Canvas::transform() const {
  return impl_->content.transform;
}
void Canvas::setLayer(int layer) {
  impl_->layer = layer;
}
int Canvas::currentLayer() const {
  return impl_->layer;
}

void Canvas::line(const Vec2& a, const Vec2& b, const Style& style) {
  polyline({a, b}, style, false);
}

void Canvas::polyline(const std::vector<Vec2>& points, const Style& style, bool closed) {
  if (points.size() < 2) return;
  CanvasCommand& c = impl_->add(CanvasCommand::Kind::kPath, style);
  c.rings.push_back(impl_->toPage(points));
  c.closed = closed;
  // An open chain has no interior to fill.
  if (!closed) c.style.fill.reset();
}

void Canvas::polygon(const std::vector<Vec2>& ring, const Style& style) {
  polygon(std::vector<std::vector<Vec2>>{ring}, style);
}

void Canvas::polygon(const std::vector<std::vector<Vec2>>& rings, const Style& style) {
  std::vector<std::vector<Vec2>> page;
  for (const std::vector<Vec2>& r : rings)
    if (r.size() >= 3) page.push_back(impl_->toPage(r));
  if (page.empty()) return;
  CanvasCommand& c = impl_->add(CanvasCommand::Kind::kPath, style);
  c.rings = std::move(page);
  c.closed = true;
}

void Canvas::polygon(const PolygonWithHoles& region, const Style& style) {
  std::vector<std::vector<Vec2>> rings{region.outer().vertices()};
  for (const Polygon& h : region.holes()) rings.push_back(h.vertices());
  polygon(rings, style);
}

void Canvas::circle(const Vec2& centre, double radius, const Style& style) {
  if (!std::isfinite(radius) || radius < 0)
    throw InputError("circle: radius must be finite and >= 0 metres");
  dot(centre, transform().toPageLength(radius), style);
}

void Canvas::dot(const Vec2& centre, double radius_pt, const Style& style) {
  CanvasCommand& c = impl_->add(CanvasCommand::Kind::kDisc, style);
  c.p = transform().toPage(centre);
  c.radius = radius_pt;
}

void Canvas::arrow(const Vec2& from, const Vec2& to, const Style& style, double head_pt) {
  CanvasCommand& c = impl_->add(CanvasCommand::Kind::kArrow, style);
  c.p = transform().toPage(from);
  c.q = transform().toPage(to);
  c.head = head_pt;
}

void Canvas::cone(const Vec2& apex, const Vec2& direction, double half_angle, double length,
                  const Style& style) {
  if (!(direction.norm() > 0) || !std::isfinite(direction.norm()))
    throw InputError("cone: direction must be finite and non-zero");
  if (!(half_angle >= 0 && half_angle < std::numbers::pi))
    throw InputError("cone: half-angle must be in [0, pi) radians");
  if (!std::isfinite(length) || !(length > 0))
    throw InputError("cone: length must be finite and > 0 metres");
  // The arc is sampled finely enough (<= 2 degrees a step) to look round at any size.
  const double axis = std::atan2(direction.y(), direction.x());
  const int n = std::max(2, int(std::ceil(2 * half_angle / (std::numbers::pi / 90))));
  std::vector<Vec2> ring{apex};
  for (int i = 0; i <= n; ++i) {
    const double a = axis - half_angle + 2 * half_angle * i / n;
    ring.push_back(apex + length * Vec2(std::cos(a), std::sin(a)));
  }
  polygon(ring, style);
}

void Canvas::text(const Vec2& at, const std::string& text, const TextStyle& style,
                  const std::string& subscript) {
  if (text.empty() && subscript.empty()) return;
  CanvasCommand& c = impl_->add(CanvasCommand::Kind::kText, Style{});
  c.p = transform().toPage(at);
  c.text_style = style;
  c.text = text;
  c.subscript = subscript;
}

void Canvas::addLegendEntry(const LegendEntry& entry) {
  std::vector<LegendEntry>& legend = impl_->content.legend;
  const bool present = std::any_of(legend.begin(), legend.end(),
                                   [&](const LegendEntry& e) { return e.label == entry.label; });
  if (!present) legend.push_back(entry);
}

const std::vector<LegendEntry>& Canvas::legend() const {
  return impl_->content.legend;
}
void Canvas::setLegendVisible(bool on) {
  impl_->content.legend_visible = on;
}
void Canvas::setTitle(const std::string& title) {
  impl_->content.title = title;
}
void Canvas::setScaleBar(bool on) {
  impl_->content.scale_bar = on;
}
double Canvas::scaleBarLength() const {
  return impl_->content.scale_bar_length;
}
std::size_t Canvas::commandCount() const {
  return impl_->content.commands.size();
}

void Canvas::writeSvg(const std::string& path) const {
  writeFile(path, detail::renderSvg(impl_->content), "SVG");
}

void Canvas::writePng(const std::string& path, double pixels_per_point) const {
  if (!std::isfinite(pixels_per_point) || !(pixels_per_point > 0))
    throw InputError(path + ": PNG resolution must be > 0 pixels per point");
  writeFile(path, detail::renderPng(impl_->content, pixels_per_point), "PNG");
}

std::string Canvas::svg() const {
  return detail::renderSvg(impl_->content);
}

std::string Canvas::png(double pixels_per_point) const {
  if (!std::isfinite(pixels_per_point) || !(pixels_per_point > 0))
    throw InputError("PNG resolution must be > 0 pixels per point");
  return detail::renderPng(impl_->content, pixels_per_point);
}

std::pair<int, int> Canvas::pngSize(double pixels_per_point) const {
  return detail::pngPixelSize(impl_->content, pixels_per_point);
}

}  // namespace viscon
