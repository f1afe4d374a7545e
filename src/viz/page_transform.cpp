#include "viscon/viz/page_transform.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "viscon/common/error.h"

namespace viscon {

namespace {

void requireDrawingArea(double page_width, double page_height, const Margins& m) {
  const double values[] = {page_width, page_height, m.left, m.right, m.top, m.bottom};
  for (double v : values)
    if (!std::isfinite(v) || v < 0)
      throw InputError("page layout: page size and margins must be finite and >= 0");
  if (!(page_width - m.left - m.right > 0) || !(page_height - m.top - m.bottom > 0))
    throw InputError("page layout: the margins leave no drawing area on a page of " +
                     std::to_string(page_width) + " x " + std::to_string(page_height) + " points");
}

}  // namespace

PageTransform::PageTransform(const Box& world, double page_width, double page_height,
                             Margins margins)
    : world_(world), page_width_(page_width), page_height_(page_height), margins_(margins) {
  requireDrawingArea(page_width, page_height, margins);
  const double area_w = page_width - margins.left - margins.right;
  const double area_h = page_height - margins.top - margins.bottom;
  scale_ = std::min(area_w / world.width(), area_h / world.height());
  // Centre the world in the drawing area along the axis that does not constrain.
  origin_ = Vec2(margins.left + 0.5 * (area_w - scale_ * world.width()),
                 margins.top + 0.5 * (area_h - scale_ * world.height()));
}

PageTransform PageTransform::fitWidth(const Box& world, double page_width, Margins margins) {
  const double area_w = page_width - margins.left - margins.right;
  if (!std::isfinite(area_w) || !(area_w > 0))
    throw InputError("page layout: the margins leave no drawing area on a page " +
                     std::to_string(page_width) + " points wide");
  const double height = margins.top + margins.bottom + area_w * world.height() / world.width();
  return PageTransform(world, page_width, height, margins);
}

Vec2 PageTransform::toPage(const Vec2& w) const {
  return origin_ + scale_ * Vec2(w.x() - world_.lo().x(), world_.hi().y() - w.y());
}

Vec2 PageTransform::toWorld(const Vec2& p) const {
  const Vec2 d = (p - origin_) / scale_;
  return Vec2(world_.lo().x() + d.x(), world_.hi().y() - d.y());
}

Vec2 PageTransform::toPageVector(const Vec2& v) const {
  return scale_ * Vec2(v.x(), -v.y());
}

}  // namespace viscon
