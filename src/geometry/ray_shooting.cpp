#include "viscon/geometry/ray_shooting.h"

#include "viscon/geometry/segment_distance.h"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/predicates.h"

namespace viscon {

namespace {

void checkRay(const Vec2& p, const Vec2& d) {
  requireFinite(p, "ray origin");
  requireFinite(d, "ray direction");
  if (d.isZero(0.0)) throw InputError("ray direction: expected a non-zero vector, got (0, 0)");
}

// Exact sign of (x − p)·d for a point x on the ray's line: compare the coordinate along
// which d is larger (exact comparisons of doubles).
int aheadSign(const Vec2& p, const Vec2& d, const Vec2& x) {
  const int axis = std::abs(d.x()) >= std::abs(d.y()) ? 0 : 1;
  const double delta = x[axis] - p[axis];  // only its sign is used; exact sign of a − b
  const int s = delta > 0 ? 1 : (delta < 0 ? -1 : 0);
  return d[axis] > 0 ? s : -s;
}

// Keeps the better of two hits: smaller t, then lower index.
void keepBest(std::optional<RayHit>& best, std::size_t index, double t, const Vec2& p,
              const Vec2& d) {
  if (!best || t < best->t || (t == best->t && index < best->segment))
    best = RayHit{index, t, p + t * d};
}

}  // namespace

std::optional<double> rayHitsSegment(const Vec2& p, const Vec2& d, const Segment& s) {
  const int sa = sideOfLine(p, d, s.a), sb = sideOfLine(p, d, s.b);
  if (sa * sb > 0) return std::nullopt;  // both end points strictly on one side
  if (sa == 0 && sb == 0) {
    // On the ray's line: hit at the nearer end point ahead, unless the ray starts on it.
    const int ha = aheadSign(p, d, s.a), hb = aheadSign(p, d, s.b);
    if (ha <= 0 || hb <= 0) return std::nullopt;
    const Vec2& near = (s.a - p).squaredNorm() <= (s.b - p).squaredNorm() ? s.a : s.b;
    return std::max((near - p).dot(d) / d.squaredNorm(), std::numeric_limits<double>::min());
  }
  // sign(t) = orientation(a, b, p) · sign(cross(d, b − a)) (t = cross(b−a, p−a) / cross(d, b−a)).
  const int o = static_cast<int>(orientation(s.a, s.b, p));
  const int den = sideOfLine(s.a, d, s.b);
  if (o == 0 || o * den < 0) return std::nullopt;
  const Vec2 e = s.b - s.a;
  double t = cross2(e, p - s.a) / cross2(d, e);
  if (!std::isfinite(t)) {
    // Nearly parallel: the denominator rounded to zero though its exact sign is not zero.
    // In rational arithmetic on the doubles (the quotient is then finite).
    const mpq_class ex = mpq_class(s.b.x()) - s.a.x(), ey = mpq_class(s.b.y()) - s.a.y();
    const mpq_class wx = mpq_class(p.x()) - s.a.x(), wy = mpq_class(p.y()) - s.a.y();
    const mpq_class num = ex * wy - ey * wx, dd = mpq_class(d.x()) * ey - mpq_class(d.y()) * ex;
    t = mpq_class(num / dd).get_d();
  }
  return std::max(t, std::numeric_limits<double>::min());  // exactly positive
}

std::optional<RayHit> firstHit(std::span<const Segment> segments, const Vec2& p, const Vec2& d) {
  checkRay(p, d);
  std::optional<RayHit> best;
  for (std::size_t i = 0; i < segments.size(); ++i)
    if (const auto t = rayHitsSegment(p, d, segments[i])) keepBest(best, i, *t, p, d);
  return best;
}

RayShooter::RayShooter(std::vector<Segment> segments) : segments_(std::move(segments)) {
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const std::string name = "ray-shooting segment " + std::to_string(i);
    requireFinite(segments_[i].a, name);
    requireFinite(segments_[i].b, name);
    if (segments_[i].a == segments_[i].b)
      throw InputError(name + ": expected distinct end points, got " + format(segments_[i].a) +
                       " twice");
  }
  if (segments_.empty()) return;
  Vec2 lo = segments_[0].a, hi = lo;
  for (const Segment& s : segments_) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
  }
  // About one cell per segment, cells roughly square; degenerate extents get one row.
  const Vec2 ext = (hi - lo).cwiseMax(Vec2::Constant(1e-300));
  const double n = static_cast<double>(segments_.size());
  const double side = std::sqrt(ext.x() * ext.y() / n);
  nx_ = std::clamp(static_cast<int>(std::ceil(ext.x() / std::max(side, ext.x() / 2048))), 1, 2048);
  ny_ = std::clamp(static_cast<int>(std::ceil(ext.y() / std::max(side, ext.y() / 2048))), 1, 2048);
  lo_ = lo;
  cell_ = Vec2(ext.x() / nx_, ext.y() / ny_);
  // Each segment goes into every cell its bounding box, grown by a small margin, touches:
  // the margin absorbs the rounding of the traversal near cell borders.
  const Vec2 margin = 1e-6 * cell_;
  const auto cellRange = [&](const Segment& s, int& x0, int& x1, int& y0, int& y1) {
    const Vec2 a = (s.a.cwiseMin(s.b) - margin - lo_).cwiseQuotient(cell_);
    const Vec2 b = (s.a.cwiseMax(s.b) + margin - lo_).cwiseQuotient(cell_);
    x0 = std::clamp(static_cast<int>(std::floor(a.x())), 0, nx_ - 1);
    x1 = std::clamp(static_cast<int>(std::floor(b.x())), 0, nx_ - 1);
    y0 = std::clamp(static_cast<int>(std::floor(a.y())), 0, ny_ - 1);
    y1 = std::clamp(static_cast<int>(std::floor(b.y())), 0, ny_ - 1);
  };
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::size_t> count(cells + 1, 0);
  int x0, x1, y0, y1;
  for (const Segment& s : segments_) {
    cellRange(s, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++count[static_cast<std::size_t>(y * nx_ + x) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  start_ = count;
  items_.resize(start_.back());
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    cellRange(segments_[i], x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) items_[count[static_cast<std::size_t>(y * nx_ + x)]++] = i;
  }
}

std::optional<RayHit> RayShooter::shoot(const Vec2& p, const Vec2& d) const {
  checkRay(p, d);
  if (segments_.empty()) return std::nullopt;
  // Clip the ray to the grid box (slabs) to find where the walk starts and ends.
  const Vec2 hi = lo_ + Vec2(nx_ * cell_.x(), ny_ * cell_.y());
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (p[k] < lo_[k] || p[k] > hi[k]) return std::nullopt;
      continue;
    }
    double ta = (lo_[k] - p[k]) / d[k], tb = (hi[k] - p[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return std::nullopt;
  const Vec2 start = p + t0 * d;
  // Clamped before the conversion: far from the grid the cell index overflows an int
  // (undefined behaviour), e.g. a ray starting 1e30 away from a tiny grid.
  const auto cell = [](double offset, double size, int count) {
    return static_cast<int>(std::clamp(std::floor(offset / size), 0.0, double(count - 1)));
  };
  int cx = cell(start.x() - lo_.x(), cell_.x(), nx_);
  int cy = cell(start.y() - lo_.y(), cell_.y(), ny_);
  const double inf = std::numeric_limits<double>::infinity();
  const int stepX = d.x() > 0 ? 1 : -1, stepY = d.y() > 0 ? 1 : -1;
  const double dtx = d.x() != 0 ? cell_.x() / std::abs(d.x()) : inf;
  const double dty = d.y() != 0 ? cell_.y() / std::abs(d.y()) : inf;
  double tx = d.x() != 0 ? (lo_.x() + (cx + (stepX > 0)) * cell_.x() - p.x()) / d.x() : inf;
  double ty = d.y() != 0 ? (lo_.y() + (cy + (stepY > 0)) * cell_.y() - p.y()) / d.y() : inf;
  std::optional<RayHit> best;
  for (int steps = 0; steps <= nx_ + ny_ + 2; ++steps) {
    const std::size_t c = static_cast<std::size_t>(cy * nx_ + cx);
    for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
      const std::size_t i = items_[k];
      if (const auto t = rayHitsSegment(p, d, segments_[i])) keepBest(best, i, *t, p, d);
    }
    const double exit = std::min(tx, ty);
    if (best && best->t <= exit) break;  // nothing in a later cell can be nearer
    if (tx < ty) {
      cx += stepX;
      tx += dtx;
    } else {
      cy += stepY;
      ty += dty;
    }
    if (cx < 0 || cx >= nx_ || cy < 0 || cy >= ny_) break;
  }
  return best;
}

double distanceToSegment(const Vec2& p, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double len2 = e.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - s.a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (s.a + u * e - p).norm();
}

}  // namespace viscon
