// Minkowski sums and configuration-space obstacles of a translating polygonal robot.
#pragma once

#include <optional>
#include <span>

#include "viscon/geometry/polygon_set.h"

namespace viscon {

/// Exact Minkowski sum A ⊕ B = {a + b : a ∈ A, b ∈ B} of two simple polygons (convex or
/// not). The result may have holes. Computed with exact arithmetic (reduced convolution).
PolygonSet minkowskiSum(const Polygon& a, const Polygon& b);

/// Exact Minkowski sum of a region and a simple polygon (each piece, holes included).
PolygonSet minkowskiSum(const PolygonSet& a, const Polygon& b);

/// C-obstacle (DESIGN §6) of obstacle O for a translating robot R whose reference point is
/// the origin of its own frame: CO = O ⊕ (−R) = {q : (R + q) ∩ O ≠ ∅}, the positions q of
/// the reference point at which the robot overlaps O. An absent robot is a point robot:
/// CO = O.
PolygonSet cObstacle(const Polygon& obstacle, const std::optional<Polygon>& robot);

/// Union of the C-obstacles of all `obstacles` (exact), the forbidden configurations.
PolygonSet cObstacleUnion(std::span<const Polygon> obstacles, const std::optional<Polygon>& robot);

}  // namespace viscon
