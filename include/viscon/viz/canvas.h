// A drawing of a planar world that is written as SVG and as PNG from one code path.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "viscon/common/types.h"
#include "viscon/geometry/polygon_with_holes.h"
#include "viscon/viz/legend.h"
#include "viscon/viz/page_transform.h"
#include "viscon/viz/style.h"

namespace viscon {

/// Stacking order of what a Canvas draws: a higher layer is painted over a lower one;
/// within a layer, in call order. The named values are the ones the scene pictures use
/// (viz/scene_drawing.h, viz/plan_drawing.h); any int works.
namespace layer {
inline constexpr int kBackground = 0;  ///< outside of the bounds, field of view
inline constexpr int kRegions = 10;    ///< preimages, C-obstacles, goal regions
inline constexpr int kObstacles = 20;  ///< workspace obstacles
inline constexpr int kSurfaces = 30;   ///< visual constraint surfaces and their bands
inline constexpr int kMotion = 40;     ///< velocity cones and trajectories
inline constexpr int kMarkers = 50;    ///< camera, start ball, goal, robot
inline constexpr int kLabels = 60;     ///< text
}  // namespace layer

/// A picture of a planar world: a list of drawing commands in world coordinates (metres,
/// y up) that writeSvg() and writePng() replay, through the page transform, on a Cairo SVG
/// surface and on a Cairo image surface — the same calls in the same order, so both files
/// show the same picture. Drawing only records; nothing is rasterised until written.
///
/// Besides the world, the page carries an optional title (top margin), a scale bar
/// (bottom margin, a round length from roundScaleLength()) and a legend box (top right,
/// in the right margin when it is wide enough, else inside the drawing area), all drawn
/// over everything else.
///
/// Line widths, marker sizes and text sizes are points; positions and world lengths
/// (radii, cone lengths) are metres. A Canvas is movable, not copyable.
class Canvas {
 public:
  explicit Canvas(const PageTransform& transform);
  ~Canvas();
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) noexcept;
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  const PageTransform& transform() const;

  /// Layer of the commands that follow (see namespace layer); initially layer::kRegions.
  void setLayer(int layer);
  int currentLayer() const;

  /// The segment a–b (stroke only).
  void line(const Vec2& a, const Vec2& b, const Style& style);
  /// The open (or `closed`) chain through `points` (≥ 2 points; fewer draw nothing).
  void polyline(const std::vector<Vec2>& points, const Style& style, bool closed = false);
  /// A simple polygon (≥ 3 vertices, either orientation).
  void polygon(const std::vector<Vec2>& ring, const Style& style);
  /// A region bounded by several rings, filled with the even-odd rule: an outer ring and
  /// the holes inside it (any orientation), or several disjoint pieces.
  void polygon(const std::vector<std::vector<Vec2>>& rings, const Style& style);
  void polygon(const PolygonWithHoles& region, const Style& style);
  /// A disc of `radius` metres.
  void circle(const Vec2& centre, double radius, const Style& style);
  /// A disc of `radius_pt` points whatever the scale: a point marker.
  void dot(const Vec2& centre, double radius_pt, const Style& style);
  /// A segment from `from` to `to` with a filled head at `to` of length `head_pt` points
  /// (head filled with the stroke colour).
  void arrow(const Vec2& from, const Vec2& to, const Style& style, double head_pt = 7.0);
  /// A cone (wedge): the circular sector with apex `apex`, axis along `direction`
  /// (non-zero), half-angle `half_angle` radians in [0, π) and radius `length` metres.
  void cone(const Vec2& apex, const Vec2& direction, double half_angle, double length,
            const Style& style);
  /// A label whose anchor (style.anchor, offset by style.dx, dy points) is at `at`.
  /// `subscript`, if not empty, follows `text` set smaller and lowered ("c*" + "init").
  void text(const Vec2& at, const std::string& text, const TextStyle& style,
            const std::string& subscript = "");

  /// Adds a legend line; a label already present is not repeated.
  void addLegendEntry(const LegendEntry& entry);
  const std::vector<LegendEntry>& legend() const;
  /// Whether writeSvg()/writePng() draw the legend box (default true; entries are kept).
  void setLegendVisible(bool on);
  /// Title printed in the top margin (empty: none).
  void setTitle(const std::string& title);
  /// Whether to draw the scale bar (default true).
  void setScaleBar(bool on);
  /// Length of the scale bar, metres (roundScaleLength of the world width, 10–25 %).
  double scaleBarLength() const;

  /// Number of drawing commands recorded so far (title, legend and scale bar excluded).
  std::size_t commandCount() const;

  /// Writes an SVG file of pageWidth x pageHeight points. InputError naming `path` when
  /// it cannot be written.
  void writeSvg(const std::string& path) const;
  /// Writes a PNG of round(pageWidth · pixels_per_point) x round(pageHeight ·
  /// pixels_per_point) pixels on a white background (pixels_per_point > 0; 2 gives
  /// 144 dpi). InputError naming `path` when it cannot be written.
  void writePng(const std::string& path, double pixels_per_point = 2.0) const;
  /// The SVG document writeSvg() writes, as text (for embedding, e.g. in an HTML page).
  std::string svg() const;
  /// The PNG file writePng() writes, as bytes. InputError unless pixels_per_point > 0.
  std::string png(double pixels_per_point = 2.0) const;
  /// Pixel size writePng() gives: {width, height}.
  std::pair<int, int> pngSize(double pixels_per_point = 2.0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace viscon
