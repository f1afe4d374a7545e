#include "viscon/geometry/predicates.h"

#include <algorithm>
#include <cmath>

#include "exact.h"

namespace viscon {

namespace {

// Unit roundoff 2^-53. A determinant l − r of two rounded products of rounded differences
// has absolute error below (3u + 16u²)(|l| + |r|) (Shewchuk's bound for orient2d); we use
// 4u, which also covers sideOfLine where one factor of each product is exact. The bound
// is only valid without underflow and overflow, so tiny or huge sums take the exact path.
constexpr double kU = 0x1p-53;
constexpr double kErrBound = 4.0 * kU;
constexpr double kTiny = 1e-280;
constexpr double kHuge = 1e280;

// Sign of l − r if the filter proves it, else 2 (undecided).
int filteredSign(double l, double r) {
  const double det = l - r;
  const double sum = std::abs(l) + std::abs(r);
  if (!(sum > kTiny && sum < kHuge)) return 2;
  const double bound = kErrBound * sum;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 2;
}

}  // namespace

Orientation orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  int s = filteredSign((b.x() - a.x()) * (c.y() - a.y()), (b.y() - a.y()) * (c.x() - a.x()));
  // An exactly zero sum means both products are exactly zero only when no difference
  // underflowed; that is rare enough to hand to the exact path as well.
  if (s == 2) s = detail::exactOrientation(a, b, c);
  return static_cast<Orientation>(s);
}

int sideOfLine(const Vec2& p, const Vec2& d, const Vec2& a) {
  const int s = filteredSign(d.x() * (a.y() - p.y()), d.y() * (a.x() - p.x()));
  return s == 2 ? detail::exactSideOfLine(p, d, a) : s;
}

bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  if (orientation(a, b, p) != Orientation::kCollinear) return false;
  // Collinear: p is on the closed segment iff it is in its bounding box (exact compares).
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

bool segmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const int o1 = static_cast<int>(orientation(a0, a1, b0));
  const int o2 = static_cast<int>(orientation(a0, a1, b1));
  const int o3 = static_cast<int>(orientation(b0, b1, a0));
  const int o4 = static_cast<int>(orientation(b0, b1, a1));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  return (o1 == 0 && onSegment(a0, a1, b0)) || (o2 == 0 && onSegment(a0, a1, b1)) ||
         (o3 == 0 && onSegment(b0, b1, a0)) || (o4 == 0 && onSegment(b0, b1, a1));
}

}  // namespace viscon
