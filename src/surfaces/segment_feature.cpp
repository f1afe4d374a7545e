#include "viscon/surfaces/segment_feature.h"

#include <algorithm>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

namespace {
// Relative length below which two points of a feature count as the same point.
constexpr double kCoincidentTolerance = 1e-12;
}  // namespace

SegmentFeature::SegmentFeature(const Vec3& a, const Vec3& b) : a_(a), b_(b) {
  requireFinite(a, "segment feature start a");
  requireFinite(b, "segment feature end b");
  const double scale = std::max(a.norm(), b.norm());
  if ((b - a).norm() <= kCoincidentTolerance * scale)
    throw InputError("segment feature " + format(a) + "-" + format(b) +
                     ": zero length; expected two distinct end points");
}

std::string SegmentFeature::describe() const {
  return "segment " + format(a_) + "-" + format(b_);
}

}  // namespace viscon
