// Distance from a point to a closed segment.
#pragma once

#include "viscon/geometry/ray_shooting.h"

namespace viscon {

/// Euclidean distance from p to the closed segment s (to its end point a when a == b).
/// Computed in double.
double distanceToSegment(const Vec2& p, const Segment& s);

}  // namespace viscon
