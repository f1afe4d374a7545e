// The map from world coordinates (metres, y up) to page coordinates (points, y down).
#pragma once

#include "viscon/common/types.h"
#include "viscon/geometry/box.h"

namespace viscon {

/// Empty space around the drawing area, page points.
struct Margins {
  double left = 24, right = 24, top = 24, bottom = 24;
};

/// A similarity from the world (metres; x right, y up) to the page (points, 1/72 inch;
/// origin at the page's top-left corner, x right, y down):
///   page = origin + s · (x − xmin, ymax − y),
/// with one scale s (points per metre) on both axes, so shapes keep their aspect. The
/// world box is fitted into the drawing area (the page less its margins) as large as
/// possible and centred in it, so world corners map to drawing-area corners on the
/// constraining axis. An immutable value.
class PageTransform {
 public:
  /// Fits `world` into a page of `page_width` x `page_height` points with `margins`.
  /// InputError unless the sizes are finite and the drawing area is positive.
  PageTransform(const Box& world, double page_width, double page_height, Margins margins = {});

  /// A page `page_width` points wide whose height is chosen so that `world` fills the
  /// drawing area exactly (both axes constrain).
  static PageTransform fitWidth(const Box& world, double page_width, Margins margins = {});

  /// World point (metres) → page point (points).
  Vec2 toPage(const Vec2& world) const;
  /// Page point (points) → world point (metres); the inverse of toPage.
  Vec2 toWorld(const Vec2& page) const;
  /// World direction or displacement → page displacement (scaled, y flipped).
  Vec2 toPageVector(const Vec2& world_vector) const;
  /// A world length (metres) in points.
  double toPageLength(double metres) const { return scale_ * metres; }

  /// Points per metre.
  double scale() const { return scale_; }
  double pageWidth() const { return page_width_; }    ///< points
  double pageHeight() const { return page_height_; }  ///< points
  const Margins& margins() const { return margins_; }
  const Box& world() const { return world_; }
  /// The world box's image on the page: top-left corner (= toPage(xmin, ymax)) and size.
  Vec2 worldTopLeft() const { return origin_; }
  Vec2 worldSize() const { return {scale_ * world_.width(), scale_ * world_.height()}; }

 private:
  Box world_;
  double page_width_, page_height_;
  Margins margins_;
  double scale_ = 1;
  Vec2 origin_ = Vec2::Zero();
};

}  // namespace viscon
