#include "viscon/geometry/polygon_with_holes.h"

#include <string>

#include "viscon/common/error.h"
#include "viscon/geometry/predicates.h"

namespace viscon {

namespace {

// Exact: do the boundaries of a and b cross properly (at a point interior to two edges,
// with the edges on opposite sides of each other)?
bool properlyCross(const Polygon& a, const Polygon& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Vec2 &a0 = a.vertex(i), &a1 = a.vertex(i + 1), &b0 = b.vertex(j), &b1 = b.vertex(j + 1);
      const int o1 = static_cast<int>(orientation(a0, a1, b0));
      const int o2 = static_cast<int>(orientation(a0, a1, b1));
      const int o3 = static_cast<int>(orientation(b0, b1, a0));
      const int o4 = static_cast<int>(orientation(b0, b1, a1));
      if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    }
  }
  return false;
}

// Is any vertex or edge midpoint of `ring` located as `bad` with respect to `region`?
bool anySample(const Polygon& ring, const Polygon& region, Containment bad) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (region.locate(ring.vertex(i)) == bad) return true;
    if (region.locate(0.5 * (ring.vertex(i) + ring.vertex(i + 1))) == bad) return true;
  }
  return false;
}

}  // namespace

PolygonWithHoles::PolygonWithHoles(Polygon outer) : outer_(std::move(outer)) {}

PolygonWithHoles::PolygonWithHoles(Polygon outer, std::vector<Polygon> holes, std::string_view what)
    : outer_(std::move(outer)), holes_(std::move(holes)) {
  const std::string w(what);
  for (std::size_t h = 0; h < holes_.size(); ++h) {
    const std::string name = w + ": hole " + std::to_string(h);
    if (anySample(holes_[h], outer_, Containment::kOutside) || properlyCross(holes_[h], outer_))
      throw InputError(name + " is not inside the outer boundary");
    for (std::size_t g = 0; g < h; ++g) {
      if (properlyCross(holes_[h], holes_[g]))
        throw InputError(name + " crosses hole " + std::to_string(g));
      if (anySample(holes_[h], holes_[g], Containment::kInside) ||
          anySample(holes_[g], holes_[h], Containment::kInside))
        throw InputError(name + " overlaps hole " + std::to_string(g) +
                         " (holes must have disjoint interiors)");
    }
  }
}

double PolygonWithHoles::area() const {
  double a = outer_.area();
  for (const Polygon& h : holes_) a -= h.area();
  return a;
}

Containment PolygonWithHoles::locate(const Vec2& p) const {
  const Containment c = outer_.locate(p);
  if (c != Containment::kInside) return c;
  for (const Polygon& h : holes_) {
    const Containment ch = h.locate(p);
    if (ch == Containment::kInside) return Containment::kOutside;
    if (ch == Containment::kBoundary) return Containment::kBoundary;
  }
  return Containment::kInside;
}

}  // namespace viscon
