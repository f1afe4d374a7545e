// Axis-aligned boxes: polygon bounding boxes and workspace bounds.
#pragma once

#include <span>
#include <string_view>

#include "viscon/common/types.h"

namespace viscon {

/// Where a point lies with respect to a closed region. Decided exactly for double input.
enum class Containment { kOutside = 0, kBoundary = 1, kInside = 2 };

/// A closed axis-aligned box [lo.x, hi.x] × [lo.y, hi.y] (same length unit as the scene).
/// Used as the workspace bounds of DESIGN §8 (`world.bounds: [xmin, ymin, xmax, ymax]`).
class Box {
 public:
  /// Throws InputError (naming `what`) unless lo, hi are finite and lo < hi componentwise.
  Box(const Vec2& lo, const Vec2& hi, std::string_view what = "box");

  /// The smallest box containing all `points`. Throws InputError (naming `what`) if
  /// `points` is empty or a coordinate is not finite. The box may be degenerate (zero width
  /// or height) here: a bounding box of a segment is a segment.
  static Box around(std::span<const Vec2> points, std::string_view what = "points");

  const Vec2& lo() const { return lo_; }
  const Vec2& hi() const { return hi_; }
  double width() const { return hi_.x() - lo_.x(); }
  double height() const { return hi_.y() - lo_.y(); }
  double area() const { return width() * height(); }
  /// The box grown by `margin` ≥ 0 on every side.
  Box expanded(double margin) const;
  /// Exact: inside the open box, on its boundary, or outside.
  Containment locate(const Vec2& p) const;
  /// Exact: does the closed box overlap the closed box `other`?
  bool overlaps(const Box& other) const;

  /// Where the ray p + t d (t ≥ 0) leaves the closed box. Precondition: p in the closed box
  /// and d ≠ 0 (InputError). `t` is computed in double; `side` is 0: x = lo.x, 1: x = hi.x,
  /// 2: y = lo.y, 3: y = hi.y (the first side in this order on a tie at a corner).
  struct Exit {
    double t = 0.0;
    Vec2 point = Vec2::Zero();
    int side = 0;
  };
  Exit rayExit(const Vec2& p, const Vec2& d) const;

 private:
  Box() = default;
  Vec2 lo_ = Vec2::Zero();
  Vec2 hi_ = Vec2::Zero();
};

}  // namespace viscon
