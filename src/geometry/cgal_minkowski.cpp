// Minkowski sums, C-obstacles and disc dilation/erosion in CGAL's exact kernel. The second
// CGAL translation unit of the module (minkowski_sum_2 is the heaviest header).
#include <CGAL/minkowski_sum_2.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "cgal_bridge.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/minkowski.h"

namespace viscon {

namespace {

// Regular polygon circumscribing the disc of radius r: its edges are at distance
// R cos(π/k) from the centre with R = r / cos(π/k), inflated by a few ulps so that the
// rounded vertices still leave every edge at least r from the centre.
cg::Polygon circumscribedDisc(double r, int sides, bool reflect) {
  requirePositive(r, "disc radius");
  if (sides < 3)
    throw InputError("disc approximation: expected at least 3 sides, got " + std::to_string(sides));
  const double big = r / std::cos(std::numbers::pi / sides) * (1.0 + 16.0 * 0x1p-53);
  cg::Polygon disc;
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / sides;
    const double s = reflect ? -1.0 : 1.0;
    disc.push_back(cg::Point(s * big * std::cos(a), s * big * std::sin(a)));
  }
  return disc;
}

// p without the holes that no translate of b fits in (by bounding boxes; such a hole is
// filled in p ⊕ b). CGAL 5.5's own filter of these holes erases them from a std::deque
// through iterators that the first erasure invalidated, which crashes (or throws
// std::bad_array_new_length) when two or more are removed; removing them here first, with
// a test that holds for every hole CGAL's would remove, leaves it nothing to erase.
cg::PolygonWithHoles withoutSmallHoles(const cg::PolygonWithHoles& p, const cg::Polygon& b) {
  if (!p.has_holes()) return p;
  const CGAL::Bbox_2 bb = b.bbox();
  cg::PolygonWithHoles out(p.outer_boundary());
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) {
    const CGAL::Bbox_2 hb = h->bbox();
    const bool small = hb.ymax() - hb.ymin() <= bb.ymax() - bb.ymin() ||
                       hb.xmax() - hb.xmin() <= bb.xmax() - bb.xmin();
    if (!small) out.add_hole(*h);
  }
  return out;
}

std::shared_ptr<PolygonSet::Impl> sumSet(const cg::Set& set, const cg::Polygon& b) {
  std::vector<cg::PolygonWithHoles> sums;
  std::vector<cg::PolygonWithHoles> in;
  set.polygons_with_holes(std::back_inserter(in));
  sums.reserve(in.size());
  for (const cg::PolygonWithHoles& p : in)
    sums.push_back(CGAL::minkowski_sum_2(withoutSmallHoles(p, b), b));
  auto out = newSet();
  std::vector<cg::Polygon> none;
  out->set.join(none.begin(), none.end(), sums.begin(), sums.end());
  return out;
}

cg::PolygonWithHoles cObstaclePiece(const Polygon& obstacle, const std::optional<Polygon>& robot) {
  if (!robot) return cg::PolygonWithHoles(cg::toCgal(obstacle));
  return CGAL::minkowski_sum_2(cg::toCgal(obstacle), cg::toCgal(robot->reflected()));
}

// A simple polygon p less the disc: the holes of (B \ p) ⊕ (−D), B a box around p reaching
// beyond it by more than the disc's size; those holes are the points whose translate of D
// lies in p. One Minkowski sum instead of it and two Boolean operations (eroded's general
// way): the planner erodes every kept preimage. Nothing where a hole is not a simple ring
// (pieces of the erosion that touch), which the general way handles.
std::optional<PolygonSet> erodedPolygon(const cg::Polygon& p, const Box& bounds,
                                        const cg::Polygon& reflected) {
  cg::Polygon hole = p;
  if (hole.orientation() == CGAL::COUNTERCLOCKWISE) hole.reverse_orientation();
  cg::Polygon outer = cg::toCgal(Polygon::rectangle(bounds));
  if (outer.orientation() == CGAL::CLOCKWISE) outer.reverse_orientation();
  cg::PolygonWithHoles outside(outer);
  outside.add_hole(hole);
  const cg::PolygonWithHoles sum =
      CGAL::minkowski_sum_2(withoutSmallHoles(outside, reflected), reflected);
  std::vector<cg::Polygon> pieces;
  for (auto h = sum.holes_begin(); h != sum.holes_end(); ++h) {
    // The convolution leaves collinear vertices; the Boolean operations would drop them.
    const std::vector<cg::Point> ring(h->vertices_begin(), h->vertices_end());
    cg::Polygon piece;
    const std::size_t n = ring.size();
    for (std::size_t i = n; i-- > 0;)
      if (CGAL::orientation(ring[(i + 1) % n], ring[i], ring[(i + n - 1) % n]) != CGAL::COLLINEAR)
        piece.push_back(ring[i]);
    if (piece.size() < 3 || !piece.is_simple() || piece.orientation() != CGAL::COUNTERCLOCKWISE)
      return std::nullopt;
    pieces.push_back(std::move(piece));
  }
  auto set = newSet();
  set->set.join(pieces.begin(), pieces.end());
  return wrap(std::move(set));
}

}  // namespace

PolygonSet minkowskiSum(const Polygon& a, const Polygon& b) {
  return wrap(newSet(CGAL::minkowski_sum_2(cg::toCgal(a), cg::toCgal(b))));
}

PolygonSet minkowskiSum(const PolygonSet& a, const Polygon& b) {
  return wrap(sumSet(a.impl().set, cg::toCgal(b)));
}

PolygonSet cObstacle(const Polygon& obstacle, const std::optional<Polygon>& robot) {
  return wrap(newSet(cObstaclePiece(obstacle, robot)));
}

PolygonSet cObstacleUnion(std::span<const Polygon> obstacles, const std::optional<Polygon>& robot) {
  std::vector<cg::PolygonWithHoles> pieces;
  pieces.reserve(obstacles.size());
  for (const Polygon& o : obstacles) pieces.push_back(cObstaclePiece(o, robot));
  auto out = newSet();
  std::vector<cg::Polygon> none;
  out->set.join(none.begin(), none.end(), pieces.begin(), pieces.end());
  return wrap(std::move(out));
}

PolygonSet PolygonSet::dilated(double r, int sides) const {
  return wrap(sumSet(impl_->set, circumscribedDisc(r, sides, false)));
}

PolygonSet PolygonSet::eroded(double r, int sides) const {
  // S ⊖ D = S \ ((B \ S) ⊕ (−D)) for any box B reaching more than the disc's size beyond S.
  if (empty()) return *this;
  // Every point of the result is at least r from the complement, so a set narrower than 2r
  // (its exact box lies within 1e-9 relative of the rounded one) erodes to nothing.
  const Box box = boundingBox();
  const double slack = 1e-9 * (1.0 + box.lo().norm() + box.hi().norm());
  if (std::min(box.width(), box.height()) + 2.0 * slack < 2.0 * r) return PolygonSet();
  const cg::Polygon reflected = circumscribedDisc(r, sides, true);
  const double reach = 2.0 * r / std::cos(std::numbers::pi / sides);
  std::vector<cg::PolygonWithHoles> in;
  impl_->set.polygons_with_holes(std::back_inserter(in));
  if (in.size() == 1 && !in.front().has_holes()) {
    const Box around = box.expanded(reach);
    if (std::optional<PolygonSet> out = erodedPolygon(in.front().outer_boundary(), around, reflected))
      return *out;
  }
  const PolygonSet outside = complement(box.expanded(reach));
  const std::shared_ptr<const PolygonSet::Impl> grown = sumSet(outside.impl().set, reflected);
  auto set = newSet(impl_->set);
  set->set.difference(grown->set);
  return wrap(std::move(set));
}

}  // namespace viscon
