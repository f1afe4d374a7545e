// Internal: the recorded drawing commands of a Canvas, in page coordinates, and the
// replay entry points implemented with Cairo in canvas_painter.cpp.
#pragma once

#include <string>
#include <vector>

#include "viscon/common/types.h"
#include "viscon/viz/legend.h"
#include "viscon/viz/page_transform.h"
#include "viscon/viz/style.h"

namespace viscon::detail {

/// One recorded command. Coordinates are page points (y down): the world-to-page transform
/// is applied when recording, so replaying needs no world geometry.
struct CanvasCommand {
  enum class Kind { kPath, kDisc, kArrow, kText };
  Kind kind = Kind::kPath;
  int layer = 0;
  std::vector<std::vector<Vec2>> rings;     ///< kPath: the subpaths
  bool closed = false;                      ///< kPath: close every subpath
  Vec2 p = Vec2::Zero(), q = Vec2::Zero();  ///< kDisc: centre p; kArrow: p → q; kText: anchor p
  double radius = 0;                        ///< kDisc: radius, points
  double head = 0;                          ///< kArrow: head length, points
  Style style;
  TextStyle text_style;
  std::string text, subscript;
};

/// Everything a replay needs: the page, the commands and the page decorations.
struct CanvasContent {
  PageTransform transform;
  std::vector<CanvasCommand> commands;
  std::vector<LegendEntry> legend;
  bool legend_visible = true;
  std::string title;
  bool scale_bar = true;
  double scale_bar_length = 0;  ///< metres
};

/// The SVG document (page size in points). InternalError if Cairo fails.
std::string renderSvg(const CanvasContent& content);
/// The PNG file's bytes at `pixels_per_point`. InternalError if Cairo fails.
std::string renderPng(const CanvasContent& content, double pixels_per_point);
/// Pixel size of renderPng's image.
std::pair<int, int> pngPixelSize(const CanvasContent& content, double pixels_per_point);

}  // namespace viscon::detail
