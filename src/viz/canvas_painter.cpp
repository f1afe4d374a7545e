// Replays a Canvas's commands on a Cairo context: the one code path behind both the SVG
// and the PNG output. Cairo stays inside this file.
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "canvas_commands.h"
#include "viscon/common/error.h"
#include "viscon/viz/scale_bar.h"

namespace viscon::detail {

namespace {

constexpr const char* kFontFamily = "DejaVu Sans";
constexpr double kSubscriptScale = 0.72;  // subscript size relative to the text
constexpr double kSubscriptDrop = 0.28;   // subscript baseline drop, em

void setColor(cairo_t* cr, const Color& c) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

void appendRings(cairo_t* cr, const std::vector<std::vector<Vec2>>& rings, bool closed) {
  for (const std::vector<Vec2>& ring : rings) {
    cairo_move_to(cr, ring[0].x(), ring[0].y());
    for (std::size_t i = 1; i < ring.size(); ++i) cairo_line_to(cr, ring[i].x(), ring[i].y());
    if (closed) cairo_close_path(cr);
  }
}

void applyStroke(cairo_t* cr, const Style& s) {
  cairo_set_line_width(cr, s.line_width);
  cairo_set_line_cap(cr, s.round_caps ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, s.round_caps ? CAIRO_LINE_JOIN_ROUND : CAIRO_LINE_JOIN_MITER);
  cairo_set_dash(cr, s.dash.empty() ? nullptr : s.dash.data(), int(s.dash.size()), 0.0);
}

// Fills then strokes the current path as `s` asks, consuming it.
void paintPath(cairo_t* cr, const Style& s) {
  if (s.fill) {
    setColor(cr, *s.fill);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
    if (s.stroke)
      cairo_fill_preserve(cr);
    else
      cairo_fill(cr);
  }
  if (s.stroke) {
    applyStroke(cr, s);
    setColor(cr, *s.stroke);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void selectFont(cairo_t* cr, const TextStyle& t, double size) {
  cairo_select_font_face(cr, kFontFamily,
                         t.italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
                         t.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

// Horizontal advance of `text` at the current font.
double advance(cairo_t* cr, const std::string& text) {
  if (text.empty()) return 0;
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

struct TextBox {
  double width = 0, ascent = 0, descent = 0;
};

TextBox measure(cairo_t* cr, const TextStyle& t, const std::string& text,
                const std::string& subscript) {
  TextBox box;
  selectFont(cr, t, t.size);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  box.ascent = 0.75 * fe.ascent;  // DejaVu's ascent includes accents; caps are ~0.73 em
  box.descent = fe.descent;
  box.width = advance(cr, text);
  if (!subscript.empty()) {
    selectFont(cr, t, t.size * kSubscriptScale);
    box.width += advance(cr, subscript);
    box.descent = std::max(box.descent, kSubscriptDrop * t.size + 0.25 * t.size);
  }
  return box;
}

// Draws a label with its anchor at `at` (page points): glyph outlines, a white halo under
// them, so SVG and PNG show identical shapes.
void paintText(cairo_t* cr, Vec2 at, const TextStyle& t, const std::string& text,
               const std::string& subscript) {
  const TextBox box = measure(cr, t, text, subscript);
  at += Vec2(t.dx, t.dy);
  double x = at.x(), baseline = at.y() + 0.5 * box.ascent;
  switch (t.anchor) {
    case TextAnchor::kLeft:
      break;
    case TextAnchor::kCentre:
      x -= 0.5 * box.width;
      break;
    case TextAnchor::kRight:
      x -= box.width;
      break;
    case TextAnchor::kAbove:
      x -= 0.5 * box.width;
      baseline = at.y() - 0.6 * box.descent;
      break;
    case TextAnchor::kBelow:
      x -= 0.5 * box.width;
      baseline = at.y() + box.ascent;
      break;
  }
  cairo_new_path(cr);
  selectFont(cr, t, t.size);
  cairo_move_to(cr, x, baseline);
  cairo_text_path(cr, text.c_str());
  if (!subscript.empty()) {
    const double sub_x = x + advance(cr, text);
    selectFont(cr, t, t.size * kSubscriptScale);
    cairo_move_to(cr, sub_x, baseline + kSubscriptDrop * t.size);
    cairo_text_path(cr, subscript.c_str());
  }
  if (t.halo > 0) {
    cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
    cairo_set_line_width(cr, t.halo);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_stroke_preserve(cr);
  }
  setColor(cr, t.color);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  cairo_fill(cr);
}

void paintArrow(cairo_t* cr, const CanvasCommand& c) {
  const Color color = c.style.stroke ? *c.style.stroke : Color{};
  const Vec2 d = c.q - c.p;
  const double len = d.norm();
  if (!(len > 0)) return;
  const Vec2 u = d / len, n(-u.y(), u.x());
  const double head = std::min(c.head, len);
  const Vec2 base = c.q - head * u;
  // Shaft up to the head's base, so a wide line does not poke through the tip.
  cairo_move_to(cr, c.p.x(), c.p.y());
  cairo_line_to(cr, base.x(), base.y());
  Style shaft = c.style;
  shaft.fill.reset();
  shaft.stroke = color;
  paintPath(cr, shaft);
  const double half = 0.45 * head;
  cairo_move_to(cr, c.q.x(), c.q.y());
  cairo_line_to(cr, base.x() + half * n.x(), base.y() + half * n.y());
  cairo_line_to(cr, base.x() - half * n.x(), base.y() - half * n.y());
  cairo_close_path(cr);
  paintPath(cr, Style::filled(color));
}

void paintCommand(cairo_t* cr, const CanvasCommand& c) {
  switch (c.kind) {
    case CanvasCommand::Kind::kPath:
      appendRings(cr, c.rings, c.closed);
      paintPath(cr, c.style);
      break;
    case CanvasCommand::Kind::kDisc:
      cairo_new_sub_path(cr);
      cairo_arc(cr, c.p.x(), c.p.y(), c.radius, 0, 2 * std::numbers::pi);
      cairo_close_path(cr);
      paintPath(cr, c.style);
      break;
    case CanvasCommand::Kind::kArrow:
      paintArrow(cr, c);
      break;
    case CanvasCommand::Kind::kText:
      paintText(cr, c.p, c.text_style, c.text, c.subscript);
      break;
  }
}

void paintLegend(cairo_t* cr, const CanvasContent& content) {
  if (content.legend.empty() || !content.legend_visible) return;
  const PageTransform& tf = content.transform;
  TextStyle label;
  label.size = 9;
  label.halo = 0;
  constexpr double kPad = 7, kSymbol = 18, kGap = 6, kRow = 15;
  double text_w = 0;
  for (const LegendEntry& e : content.legend)
    text_w = std::max(text_w, measure(cr, label, e.label, "").width);
  const double w = 2 * kPad + kSymbol + kGap + text_w;
  const double h = 2 * kPad + kRow * double(content.legend.size()) - 4;
  const Vec2 world_tl = tf.worldTopLeft();
  const double world_right = world_tl.x() + tf.worldSize().x();
  // In the right margin when it fits, else inside the drawing's top-right corner.
  const bool outside = tf.pageWidth() - world_right >= w + 12;
  const double x0 = outside ? world_right + 12 : world_right - w - 8;
  const double y0 = outside ? world_tl.y() : world_tl.y() + 8;
  cairo_rectangle(cr, x0, y0, w, h);
  paintPath(cr, Style::outlined(Color{1, 1, 1, 0.92}, Color::hex(0xadb5bd), 0.8));
  for (std::size_t i = 0; i < content.legend.size(); ++i) {
    const LegendEntry& e = content.legend[i];
    const double cy = y0 + kPad + 5 + kRow * double(i);
    const double sx = x0 + kPad;
    switch (e.symbol) {
      case LegendSymbol::kSwatch: {
        Style s = e.style;
        s.line_width = std::min(s.line_width, 1.5);
        cairo_rectangle(cr, sx, cy - 5, kSymbol, 10);
        paintPath(cr, s);
        break;
      }
      case LegendSymbol::kLine: {
        Style s = e.style;
        s.fill.reset();
        s.line_width = std::min(s.line_width, 3.0);
        cairo_move_to(cr, sx, cy);
        cairo_line_to(cr, sx + kSymbol, cy);
        paintPath(cr, s);
        break;
      }
      case LegendSymbol::kDot:
        cairo_new_sub_path(cr);
        cairo_arc(cr, sx + 0.5 * kSymbol, cy, 3.5, 0, 2 * std::numbers::pi);
        paintPath(cr, e.style);
        break;
    }
    paintText(cr, Vec2(sx + kSymbol + kGap, cy), label, e.label, "");
  }
}

void paintScaleBar(cairo_t* cr, const CanvasContent& content) {
  const PageTransform& tf = content.transform;
  const double len = tf.toPageLength(content.scale_bar_length);
  const Vec2 tl = tf.worldTopLeft();
  const double bottom = tl.y() + tf.worldSize().y();
  const bool outside = tf.pageHeight() - bottom >= 26;
  const double x = tl.x() + (outside ? 0 : 10);
  const double y = outside ? bottom + 14 : bottom - 12;
  const Color ink = Color::hex(0x343a40);
  cairo_move_to(cr, x, y - 4);
  cairo_line_to(cr, x, y);
  cairo_line_to(cr, x + len, y);
  cairo_line_to(cr, x + len, y - 4);
  paintPath(cr, Style::stroked(ink, 1.4));
  TextStyle t;
  t.size = 9;
  t.color = ink;
  paintText(cr, Vec2(x + len + 6, y - 2), t, formatLength(content.scale_bar_length), "");
}

void paintPage(cairo_t* cr, const CanvasContent& content) {
  cairo_rectangle(cr, 0, 0, content.transform.pageWidth(), content.transform.pageHeight());
  paintPath(cr, Style::filled(Color::hex(0xffffff)));
  // Stable by layer: within a layer, call order.
  std::vector<std::size_t> order(content.commands.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return content.commands[a].layer < content.commands[b].layer;
  });
  for (std::size_t i : order) paintCommand(cr, content.commands[i]);
  if (!content.title.empty() && content.transform.worldTopLeft().y() >= 20) {
    TextStyle t;
    t.size = 12;
    t.bold = true;
    t.halo = 0;
    paintText(cr, content.transform.worldTopLeft() + Vec2(0, -10), t, content.title, "");
  }
  if (content.scale_bar) paintScaleBar(cr, content);
  paintLegend(cr, content);
}

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void checkStatus(cairo_status_t status, const char* what) {
  VISCON_CHECK(status == CAIRO_STATUS_SUCCESS,
               std::string("Cairo failed to ") + what + ": " + cairo_status_to_string(status));
}

// Owns a surface and a context; releases both on every path.
struct CairoTarget {
  cairo_surface_t* surface;
  cairo_t* cr;
  explicit CairoTarget(cairo_surface_t* s) : surface(s), cr(cairo_create(s)) {}
  ~CairoTarget() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }
  CairoTarget(const CairoTarget&) = delete;
  CairoTarget& operator=(const CairoTarget&) = delete;
};

}  // namespace

std::string renderSvg(const CanvasContent& content) {
  std::string out;
  {
    CairoTarget t(cairo_svg_surface_create_for_stream(
        appendToString, &out, content.transform.pageWidth(), content.transform.pageHeight()));
    checkStatus(cairo_surface_status(t.surface), "create an SVG surface");
    cairo_svg_surface_set_document_unit(t.surface, CAIRO_SVG_UNIT_PT);
    paintPage(t.cr, content);
    checkStatus(cairo_status(t.cr), "draw the SVG page");
    cairo_surface_finish(t.surface);
    checkStatus(cairo_surface_status(t.surface), "finish the SVG document");
  }
  return out;
}

std::pair<int, int> pngPixelSize(const CanvasContent& content, double pixels_per_point) {
  return {int(std::lround(content.transform.pageWidth() * pixels_per_point)),
          int(std::lround(content.transform.pageHeight() * pixels_per_point))};
}

std::string renderPng(const CanvasContent& content, double pixels_per_point) {
  const auto [w, h] = pngPixelSize(content, pixels_per_point);
  VISCON_CHECK(w > 0 && h > 0 && w <= 32767 && h <= 32767,
               "PNG size out of Cairo's range: " + std::to_string(w) + " x " + std::to_string(h));
  CairoTarget t(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
  checkStatus(cairo_surface_status(t.surface), "create an image surface");
  cairo_scale(t.cr, pixels_per_point, pixels_per_point);
  paintPage(t.cr, content);
  checkStatus(cairo_status(t.cr), "draw the PNG page");
  cairo_surface_flush(t.surface);
  std::string out;
  checkStatus(cairo_surface_write_to_png_stream(t.surface, appendToString, &out), "encode the PNG");
  return out;
}

}  // namespace viscon::detail
