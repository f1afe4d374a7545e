#include "viscon/surfaces/polyline_feature.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {
constexpr double kCoincidentTolerance = 1e-12;
}  // namespace

PolylineFeature::PolylineFeature(std::vector<Vec3> points) : points_(std::move(points)) {
  if (points_.size() < 2)
    throw InputError("polyline feature: expected at least 2 points, got " +
                     std::to_string(points_.size()));
  for (std::size_t i = 0; i < points_.size(); ++i)
    requireFinite(points_[i], "polyline feature point " + std::to_string(i));
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const double scale = std::max(points_[i].norm(), points_[i + 1].norm());
    if ((points_[i + 1] - points_[i]).norm() <= kCoincidentTolerance * scale)
      throw InputError("polyline feature: repeated consecutive points " + std::to_string(i) +
                       " and " + std::to_string(i + 1) + " at " + format(points_[i]) +
                       "; expected distinct consecutive points");
  }
}

SegmentFeature PolylineFeature::piece(int i) const {
  VISCON_CHECK(i >= 0 && i < pieceCount(), "polyline piece index out of range");
  return SegmentFeature(points_[i], points_[i + 1]);
}

int PolylineFeature::pieceIndex(double tau) const {
  if (!(tau > 0.0)) return 0;  // also catches NaN
  const double last = pieceCount() - 1;
  return static_cast<int>(std::min(std::floor(tau), last));
}

Vec3 PolylineFeature::point(double tau) const {
  const int i = pieceIndex(tau);
  return points_[i] + (tau - i) * (points_[i + 1] - points_[i]);
}

Vec3 PolylineFeature::derivative(double tau) const {
  const int i = pieceIndex(tau);
  return points_[i + 1] - points_[i];
}

std::string PolylineFeature::describe() const {
  return "polyline of " + std::to_string(points_.size()) + " points starting at " +
         format(points_.front());
}

}  // namespace viscon
