// Module-internal construction of polygons from trusted vertex lists (results of exact
// operations, rounded), skipping the O(n²) validation of user input.
#pragma once

#include <vector>

#include "viscon/geometry/polygon_with_holes.h"

namespace viscon::detail {

struct PolygonAccess {
  static Polygon trusted(std::vector<Vec2> vertices) {
    return Polygon(std::move(vertices), Polygon::Trusted{});
  }
  static PolygonWithHoles trusted(Polygon outer, std::vector<Polygon> holes) {
    return PolygonWithHoles(std::move(outer), std::move(holes), PolygonWithHoles::Trusted{});
  }
};

}  // namespace viscon::detail
