#include "drawing_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace viscon::detail {

std::optional<std::pair<double, double>> clipRay(const Vec2& o, const Vec2& d, const Box& box) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = box.lo()[axis], hi = box.hi()[axis];
    if (d[axis] == 0) {
      if (o[axis] < lo || o[axis] > hi) return std::nullopt;
      continue;
    }
    double a = (lo - o[axis]) / d[axis], b = (hi - o[axis]) / d[axis];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::nullopt;
  }
  return std::make_pair(t0, t1);
}

std::vector<Vec2> clipConvex(const std::vector<Vec2>& poly, const Box& box) {
  std::vector<Vec2> out = poly;
  // Clip against the four half-planes axis <= / >= bound in turn.
  for (int side = 0; side < 4 && !out.empty(); ++side) {
    const int axis = side / 2;
    const bool keep_below = side % 2 == 1;
    const double bound = keep_below ? box.hi()[axis] : box.lo()[axis];
    auto inside = [&](const Vec2& p) { return keep_below ? p[axis] <= bound : p[axis] >= bound; };
    std::vector<Vec2> in = std::move(out);
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Vec2& a = in[i];
      const Vec2& b = in[(i + 1) % in.size()];
      if (inside(a)) out.push_back(a);
      if (inside(a) != inside(b)) {
        const double t = (bound - a[axis]) / (b[axis] - a[axis]);
        out.push_back(a + t * (b - a));
      }
    }
  }
  if (out.size() < 3) out.clear();
  return out;
}

bool insidePolygon(const Vec2& p, const std::vector<Vec2>& ring) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      in = !in;
  }
  return in;
}

namespace {

double distanceToBoundary(const Vec2& p, const std::vector<Vec2>& ring) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % ring.size()];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

}  // namespace

Vec2 labelPoint(const std::vector<Vec2>& ring) {
  Vec2 mean = Vec2::Zero();
  for (const Vec2& v : ring) mean += v;
  if (ring.empty()) return mean;
  mean /= double(ring.size());
  Vec2 lo = ring[0], hi = ring[0];
  for (const Vec2& v : ring) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  constexpr int kGrid = 24;
  Vec2 best = mean;
  double best_d = insidePolygon(mean, ring) ? distanceToBoundary(mean, ring) : -1;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const Vec2 p(lo.x() + (hi.x() - lo.x()) * (i + 0.5) / kGrid,
                   lo.y() + (hi.y() - lo.y()) * (j + 0.5) / kGrid);
      if (!insidePolygon(p, ring)) continue;
      // Prefer points near the middle among nearly equally deep ones (ties on long bars).
      const double d = distanceToBoundary(p, ring) - 1e-3 * (p - mean).norm();
      if (d > best_d) {
        best_d = d;
        best = p;
      }
    }
  return best;
}

TextAnchor anchorToward(const Vec2& d) {
  if (std::abs(d.x()) >= std::abs(d.y()))
    return d.x() >= 0 ? TextAnchor::kLeft : TextAnchor::kRight;
  return d.y() >= 0 ? TextAnchor::kBelow : TextAnchor::kAbove;
}

}  // namespace viscon::detail
