// Exact geometric predicates on double coordinates.
//
// Every predicate here decides its answer exactly for the double inputs it is given: a
// fast floating-point evaluation is accepted when its error bound proves the sign, and
// otherwise the determinant is re-evaluated in exact rational arithmetic. Constructions
// (intersection points) are computed exactly and then rounded to double.
#pragma once

#include "viscon/common/types.h"

namespace viscon {

/// Sign of a turn: the orientation of an ordered point triple.
enum class Orientation { kClockwise = -1, kCollinear = 0, kCounterClockwise = 1 };

/// Exact orientation of (a, b, c): the sign of cross(b − a, c − a), i.e. whether c lies to
/// the left of (kCounterClockwise), on (kCollinear) or to the right of the directed line a→b.
Orientation orientation(const Vec2& a, const Vec2& b, const Vec2& c);

/// Exact sign (−1, 0, +1) of cross(d, a − p): on which side of the line through p with
/// direction d the point a lies (+1: left). `d` is a direction, not a point, so the line is
/// the one through p along d exactly (no rounding of p + d).
int sideOfLine(const Vec2& p, const Vec2& d, const Vec2& a);

/// Exact test: does the closed segment [a, b] contain p?
bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p);

/// What two closed segments have in common.
struct SegmentIntersection {
  enum Kind { kNone, kPoint, kOverlap };
  Kind kind = kNone;           ///< decided exactly
  Vec2 first = Vec2::Zero();   ///< the point (kPoint) or one end of the shared piece (kOverlap)
  Vec2 second = Vec2::Zero();  ///< other end of the shared piece (kOverlap); equals `first` else
};

/// Intersection of the closed segments [a0, a1] and [b0, b1] (each may not be a single
/// point: precondition a0 ≠ a1, b0 ≠ b1, else InputError). The kind is exact; the points are
/// the exact intersection points rounded to the nearest double (within 1 ulp).
SegmentIntersection intersectSegments(const Vec2& a0, const Vec2& a1, const Vec2& b0,
                                      const Vec2& b1);

/// Exact test: do the closed segments [a0, a1] and [b0, b1] share at least one point?
bool segmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);

}  // namespace viscon
