// Internal: small planar computations for laying out pictures (clipping to boxes, label
// positions). Plain doubles; exactness is not needed for drawing.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "viscon/common/types.h"
#include "viscon/geometry/box.h"
#include "viscon/viz/style.h"

namespace viscon::detail {

/// Parameters [t0, t1] (t0 >= 0) of the part of the ray o + t d inside the closed box,
/// or nullopt when the ray misses it (Liang–Barsky clipping).
std::optional<std::pair<double, double>> clipRay(const Vec2& o, const Vec2& d, const Box& box);

/// The convex polygon `poly` intersected with the box (Sutherland–Hodgman); empty when
/// they do not overlap.
std::vector<Vec2> clipConvex(const std::vector<Vec2>& poly, const Box& box);

/// Even-odd point-in-polygon test (boundary points may go either way).
bool insidePolygon(const Vec2& p, const std::vector<Vec2>& ring);

/// A point inside the polygon far from its boundary: the best of a grid of candidates by
/// distance to the boundary (the centroid of a non-convex polygon may lie outside it or on
/// a notch). Falls back to the vertex average for degenerate input.
Vec2 labelPoint(const std::vector<Vec2>& ring);

/// The anchor that puts a label on the side `page_direction` (page axes, y down) points
/// to, so that the label grows away from the anchor point.
TextAnchor anchorToward(const Vec2& page_direction);

}  // namespace viscon::detail
