// How shapes and labels are painted: stroke, fill, line width and dashes; font and anchor.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "viscon/viz/color.h"

namespace viscon {

/// Paint of a shape. Lengths are page points (1/72 inch), so a line looks the same at
/// every world scale. No stroke and no fill draws nothing.
struct Style {
  std::optional<Color> stroke;  ///< outline colour; none: no outline
  std::optional<Color> fill;    ///< interior colour (even-odd rule); none: no fill
  double line_width = 1.0;      ///< stroke width, points, > 0
  std::vector<double> dash;     ///< on/off lengths in points; empty: solid
  bool round_caps = false;      ///< round line caps and joins (else butt caps, miter joins)

  static Style stroked(const Color& c, double width = 1.0) {
    return {c, std::nullopt, width, {}, false};
  }
  static Style filled(const Color& c) { return {std::nullopt, c, 1.0, {}, false}; }
  static Style outlined(const Color& fill, const Color& stroke, double width = 1.0) {
    return {stroke, fill, width, {}, false};
  }
  Style dashed(std::vector<double> on_off) const {
    Style s = *this;
    s.dash = std::move(on_off);
    return s;
  }
  Style rounded() const {
    Style s = *this;
    s.round_caps = true;
    return s;
  }
};

/// Where a label's anchor point sits on the label's box.
enum class TextAnchor {
  kLeft,    ///< anchor at the left end, vertically centred
  kCentre,  ///< anchor at the centre of the box
  kRight,   ///< anchor at the right end, vertically centred
  kAbove,   ///< anchor at the bottom middle: the label sits above the point
  kBelow,   ///< anchor at the top middle: the label hangs below the point
};

/// Paint of a text label. Sizes and offsets are page points.
struct TextStyle {
  double size = 10.0;                  ///< font size, points, > 0
  Color color = Color::hex(0x212529);  ///< glyph colour
  TextAnchor anchor = TextAnchor::kLeft;
  double dx = 0, dy = 0;  ///< offset of the anchor, points, page axes (y down)
  bool bold = false;
  bool italic = false;
  /// A white outline of this width (points) behind the glyphs keeps labels readable over
  /// shapes; 0 disables it.
  double halo = 2.5;
};

}  // namespace viscon
