// Ray shooting: the first segment hit by a ray p + t d, t > 0.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "viscon/common/types.h"
#include "viscon/geometry/box.h"

namespace viscon {

/// A closed segment from `a` to `b` (a ≠ b).
struct Segment {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
};

/// The first hit of a ray: which segment, the ray parameter and the point p + t d.
struct RayHit {
  std::size_t segment = 0;  ///< index into the segment list the query was made against
  double t = 0.0;           ///< ray parameter (> 0), in units of |d|
  Vec2 point = Vec2::Zero();
};

/// Does the ray p + t d, t > 0, hit the closed segment s, and at which t?
///
/// Exactness: whether the ray meets the segment and whether that happens at t > 0 are
/// decided exactly (sign of cross products via `sideOfLine` and `orientation`); the value
/// of t is computed in double. Conventions: a ray through an end point hits it; a ray that
/// starts on the segment's supporting line (t = 0 there) does not hit it; a segment lying
/// on the ray's line ahead of p is hit at its nearer end point.
std::optional<double> rayHitsSegment(const Vec2& p, const Vec2& d, const Segment& s);

/// First hit among `segments` by a linear scan (O(n) per query). Ties in t (a ray through
/// a shared vertex) go to the lowest index. Precondition: d ≠ 0, finite (InputError).
std::optional<RayHit> firstHit(std::span<const Segment> segments, const Vec2& p, const Vec2& d);

/// Ray shooting accelerated by a uniform grid over the segments' bounding box (about one
/// cell per segment). A query walks the cells the ray crosses and stops at the first cell
/// past the nearest hit, so a query costs O(cells crossed + segments in them); on scenes of
/// roughly uniform clutter that is O(√n) in the worst direction and O(1) for short rays.
/// Answers are those of `firstHit` (same exact hit decisions and the same tie rule).
/// Immutable after construction; queries are thread-safe.
class RayShooter {
 public:
  /// Precondition: every segment finite with a ≠ b (InputError names the segment).
  explicit RayShooter(std::vector<Segment> segments);

  std::optional<RayHit> shoot(const Vec2& p, const Vec2& d) const;
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  std::vector<Segment> segments_;
  Vec2 lo_ = Vec2::Zero();    // grid origin
  Vec2 cell_ = Vec2::Ones();  // cell size
  int nx_ = 1, ny_ = 1;
  std::vector<std::size_t> start_;  // CSR: cell c holds items_[start_[c] .. start_[c+1])
  std::vector<std::size_t> items_;
};

}  // namespace viscon
