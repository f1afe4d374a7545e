#include "viscon/geometry/box.h"

#include <cmath>
#include <limits>
#include <string>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

Box::Box(const Vec2& lo, const Vec2& hi, std::string_view what) : lo_(lo), hi_(hi) {
  requireFinite(lo, std::string(what) + " lower corner");
  requireFinite(hi, std::string(what) + " upper corner");
  if (!(lo.x() < hi.x() && lo.y() < hi.y()))
    throw InputError(std::string(what) + ": expected [xmin, ymin, xmax, ymax] with xmin < xmax " +
                     "and ymin < ymax, got lower corner " + format(lo) + " and upper corner " +
                     format(hi));
}

Box Box::around(std::span<const Vec2> points, std::string_view what) {
  if (points.empty()) throw InputError(std::string(what) + ": expected at least one point");
  Box box;
  box.lo_ = box.hi_ = points.front();
  for (std::size_t i = 0; i < points.size(); ++i) {
    requireFinite(points[i], std::string(what) + " point " + std::to_string(i));
    box.lo_ = box.lo_.cwiseMin(points[i]);
    box.hi_ = box.hi_.cwiseMax(points[i]);
  }
  return box;
}

Box Box::expanded(double margin) const {
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw InputError("box margin: expected a finite number >= 0");
  Box box = *this;
  box.lo_ -= Vec2::Constant(margin);
  box.hi_ += Vec2::Constant(margin);
  return box;
}

Containment Box::locate(const Vec2& p) const {
  if (p.x() < lo_.x() || p.x() > hi_.x() || p.y() < lo_.y() || p.y() > hi_.y())
    return Containment::kOutside;
  if (p.x() == lo_.x() || p.x() == hi_.x() || p.y() == lo_.y() || p.y() == hi_.y())
    return Containment::kBoundary;
  return Containment::kInside;
}

bool Box::overlaps(const Box& other) const {
  return lo_.x() <= other.hi_.x() && other.lo_.x() <= hi_.x() && lo_.y() <= other.hi_.y() &&
         other.lo_.y() <= hi_.y();
}

Box::Exit Box::rayExit(const Vec2& p, const Vec2& d) const {
  requireFinite(d, "ray direction");
  if (d.isZero(0.0)) throw InputError("ray direction: expected a non-zero vector, got (0, 0)");
  if (locate(p) == Containment::kOutside)
    throw InputError("ray origin: expected a point in the box, got " + format(p));
  Exit exit;
  exit.t = std::numeric_limits<double>::infinity();
  const double candidates[4] = {d.x() < 0 ? (lo_.x() - p.x()) / d.x() : exit.t,
                                d.x() > 0 ? (hi_.x() - p.x()) / d.x() : exit.t,
                                d.y() < 0 ? (lo_.y() - p.y()) / d.y() : exit.t,
                                d.y() > 0 ? (hi_.y() - p.y()) / d.y() : exit.t};
  for (int side = 0; side < 4; ++side) {
    if (candidates[side] < exit.t) {
      exit.t = candidates[side];
      exit.side = side;
    }
  }
  exit.point = p + exit.t * d;
  // Snap the exit coordinate onto the side it leaves by, so the point is on the boundary.
  if (exit.side == 0) exit.point.x() = lo_.x();
  if (exit.side == 1) exit.point.x() = hi_.x();
  if (exit.side == 2) exit.point.y() = lo_.y();
  if (exit.side == 3) exit.point.y() = hi_.y();
  return exit;
}

}  // namespace viscon
