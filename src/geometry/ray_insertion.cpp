// Rays added to a built Subdivision without a new sweep (Subdivision::withRays in the
// filtered mode). The rays of a backprojection start at vertices of the first arrangement
// and end just past the first curve that stops a motion, so they meet that arrangement's
// edges only in proper crossings and each other only in proper crossings (or at a common
// start). Each crossing is certified in interval arithmetic (CGAL::Interval_nt with the FPU
// rounding upward); the pieces of every curve are ordered along it from the crossings'
// parameter intervals; the rotation at each vertex follows from the crossing's turn or, at
// a start vertex, from the exact sector tests of the first arrangement; faces are the
// cycles of the half-edge successor map. Where any decision is not certain (a ray through
// a vertex or along a curve, two crossings too close to order, a graph that is not
// connected so that faces could have holes), it gives up and the caller runs the exact
// sweep, so the result is always the exact arrangement.
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "subdivision_impl.h"

#include "viscon/common/error.h"
#include "viscon/geometry/predicates.h"

namespace viscon {

namespace {

using Interval = CGAL::Interval_nt<false>;
constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();

struct IPoint {
  Interval x, y;
};

Interval orient(const IPoint& a, const IPoint& b, const IPoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}
// +1 or −1 where the interval proves the sign, 0 where it contains zero.
int certainSign(const Interval& v) { return v.inf() > 0.0 ? 1 : v.sup() < 0.0 ? -1 : 0; }

// A curve piece to cross: a base edge (source → target of its half-edge 2e) or a ray.
struct Piece {
  IPoint a, b;
  double xlo, xhi, ylo, yhi;  // bounding box, outward
  std::uint32_t va, vb;       // base vertices at the ends (kNoVertex: a ray's far end)
  Vec2 direction{0.0, 0.0};   // a ray's exact direction (zero for a base edge)
  const cg::Point* far = nullptr;  // a ray's exact far end
};

// One certified proper crossing of pieces p and q at parameters tp, tq (intervals in
// (0, 1) along a → b); turn = sign of cross(b − a of p, b − a of q).
struct Crossing {
  std::uint32_t p, q;
  double tp_lo, tp_hi, tq_lo, tq_hi;
  int turn;
};

Piece makePiece(const IPoint& a, const IPoint& b, std::uint32_t va, std::uint32_t vb) {
  Piece s{a, b, std::min(a.x.inf(), b.x.inf()), std::max(a.x.sup(), b.x.sup()),
          std::min(a.y.inf(), b.y.inf()), std::max(a.y.sup(), b.y.sup()), va, vb};
  return s;
}

bool sharesVertex(const Piece& p, const Piece& q) {
  return (p.va != kNoVertex && (p.va == q.va || p.va == q.vb)) ||
         (p.vb != kNoVertex && (p.vb == q.va || p.vb == q.vb));
}

// The exact end points of a piece.
std::pair<const cg::Point*, const cg::Point*> exactEnds(const Subdivision::Impl& base,
                                                        const Piece& s) {
  return {&base.exactPoint(s.va), s.far ? s.far : &base.exactPoint(s.vb)};
}

// The exact parameter along p (0 at a, 1 at b) of its proper crossing with q:
// orient(q, p.a) / (orient(q, p.a) − orient(q, p.b)).
mpq_class exactParameter(const Subdivision::Impl& base, const Piece& p, const Piece& q) {
  const auto [pa, pb] = exactEnds(base, p);
  const auto [qa, qb] = exactEnds(base, q);
  const auto& a = CGAL::exact(*qa);
  const auto& b = CGAL::exact(*qb);
  const auto orient = [&](const cg::Point& c) {
    const auto& e = CGAL::exact(c);
    return mpq_class((b.x() - a.x()) * (e.y() - a.y()) - (b.y() - a.y()) * (e.x() - a.x()));
  };
  const mpq_class o3 = orient(*pa), o4 = orient(*pb);
  return o3 / (o3 - o4);
}

// Do two rays of one direction lie on one line, exactly?
bool collinearExactly(const Subdivision::Impl& base, const Piece& p, const Piece& q) {
  CGAL::Protect_FPU_rounding<false> nearest;  // the exact kernel rounds to nearest
  const cg::Point& a = base.exactPoint(p.va);
  return CGAL::orientation(a, *p.far, base.exactPoint(q.va)) == CGAL::COLLINEAR;
}

// The pair's crossing decided in exact arithmetic, where the interval filter could not
// (end points a few units of the last place beside the other piece's line: vertices of
// one arrangement that nearly coincide). False where the pieces touch or overlap exactly
// (a degenerate meet that the caller's exact sweep handles).
bool crossPairExactly(const Subdivision::Impl& base, const std::vector<Piece>& pieces,
                      std::uint32_t i, std::uint32_t j, std::vector<Crossing>& out) {
  CGAL::Protect_FPU_rounding<false> nearest;  // the exact kernel rounds to nearest
  const auto [pa, pb] = exactEnds(base, pieces[i]);
  const auto [qa, qb] = exactEnds(base, pieces[j]);
  const auto sign = [](const cg::Point& a, const cg::Point& b, const cg::Point& c) {
    return static_cast<int>(CGAL::orientation(a, b, c));
  };
  const int s1 = sign(*pa, *pb, *qa), s2 = sign(*pa, *pb, *qb);
  if (s1 != 0 && s1 == s2) return true;
  const int s3 = sign(*qa, *qb, *pa), s4 = sign(*qa, *qb, *pb);
  if (s3 != 0 && s3 == s4) return true;
  if (s1 == 0 || s2 == 0 || s3 == 0 || s4 == 0) return false;
  const auto tp = CGAL::to_interval(exactParameter(base, pieces[i], pieces[j]));
  const auto tq = CGAL::to_interval(exactParameter(base, pieces[j], pieces[i]));
  out.push_back({i, j, tp.first, tp.second, tq.first, tq.second, s2});
  return true;
}

// The pair's crossing, if any. False where neither the filter nor exact arithmetic can
// decide it.
bool crossPair(const Subdivision::Impl& base, const std::vector<Piece>& pieces, std::uint32_t i,
               std::uint32_t j, std::vector<Crossing>& out) {
  const Piece& p = pieces[i];
  const Piece& q = pieces[j];
  if (p.xhi < q.xlo || q.xhi < p.xlo || p.yhi < q.ylo || q.yhi < p.ylo) return true;
  if (sharesVertex(p, q)) return true;  // meet only there: no piece lies along another
  const Interval o1 = orient(p.a, p.b, q.a), o2 = orient(p.a, p.b, q.b);
  const int s1 = certainSign(o1), s2 = certainSign(o2);
  // Two rays of one direction are parallel: they meet only when collinear, which a certain
  // side of one's start with respect to the other's line excludes.
  if (p.direction != Vec2::Zero() && p.direction == q.direction) {
    const IPoint far{p.a.x + Interval(p.direction.x()), p.a.y + Interval(p.direction.y())};
    return certainSign(orient(p.a, far, q.a)) != 0 || !collinearExactly(base, p, q);
  }
  if (s1 != 0 && s1 == s2) return true;
  const Interval o3 = orient(q.a, q.b, p.a), o4 = orient(q.a, q.b, p.b);
  const int s3 = certainSign(o3), s4 = certainSign(o4);
  if (s3 != 0 && s3 == s4) return true;
  if (s1 == 0 || s2 == 0 || s3 == 0 || s4 == 0) return crossPairExactly(base, pieces, i, j, out);
  const Interval tp = o3 / (o3 - o4), tq = o1 / (o1 - o2);
  out.push_back({i, j, tp.inf(), tp.sup(), tq.inf(), tq.sup(), s2});
  return true;
}

// Cells of a uniform grid that a piece may touch: per column of its x-extent, the rows of
// its y-extent there (widened by `margin`, so no cell it touches is missed).
struct Grid {
  double x0, y0, w, h;
  int n;
  // The index clamped to [0, n − 1] before it is converted (a far point or a degenerate
  // extent gives a quotient outside int's range).
  int index(double q) const {
    if (!(q > 0.0)) return 0;
    return q >= n - 1 ? n - 1 : static_cast<int>(q);
  }
  int col(double x) const { return index((x - x0) / w); }
  int row(double y) const { return index((y - y0) / h); }
  template <class F>
  void cells(const Piece& s, double margin, F&& f) const {
    const int c0 = col(s.xlo - margin), c1 = col(s.xhi + margin);
    const double ax = s.a.x.inf(), ay = s.a.y.inf(), bx = s.b.x.inf(), by = s.b.y.inf();
    for (int c = c0; c <= c1; ++c) {
      double lo = s.ylo, hi = s.yhi;
      if (c0 != c1 && bx != ax) {
        const double xa = std::max(s.xlo, x0 + c * w), xb = std::min(s.xhi, x0 + (c + 1) * w);
        const double ya = ay + (xa - ax) * (by - ay) / (bx - ax);
        const double yb = ay + (xb - ax) * (by - ay) / (bx - ax);
        lo = std::max(s.ylo, std::min(ya, yb));
        hi = std::min(s.yhi, std::max(ya, yb));
      }
      for (int r = row(lo - margin); r <= row(hi + margin); ++r) f(c * n + r);
    }
  }
};

// Every crossing of a ray (pieces first_ray..) with a base edge or another ray. False where
// the filter cannot decide one. Runs with the FPU rounding upward.
bool crossings(const Subdivision::Impl& base, const std::vector<Piece>& pieces,
               std::uint32_t first_ray, std::vector<Crossing>& out) {
  const auto n = static_cast<std::uint32_t>(pieces.size());
  const std::uint64_t rays = n - first_ray;
  if (rays * n <= 40000) {
    for (std::uint32_t i = first_ray; i < n; ++i)
      for (std::uint32_t j = 0; j < n; ++j)
        if ((j < first_ray || j > i) && !crossPair(base, pieces, i, j, out)) return false;
    return true;
  }
  double xlo = pieces[0].xlo, xhi = pieces[0].xhi, ylo = pieces[0].ylo, yhi = pieces[0].yhi;
  for (const Piece& s : pieces) {
    xlo = std::min(xlo, s.xlo), xhi = std::max(xhi, s.xhi);
    ylo = std::min(ylo, s.ylo), yhi = std::max(yhi, s.yhi);
  }
  const int cells = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(n))), 1, 2048);
  const Grid grid{xlo, ylo, (xhi - xlo) / cells + 1e-300, (yhi - ylo) / cells + 1e-300, cells};
  const double margin = 1e-9 * std::max(xhi - xlo, yhi - ylo);
  std::vector<std::uint32_t> start(static_cast<std::size_t>(cells) * cells + 1, 0);
  for (const Piece& s : pieces) grid.cells(s, margin, [&](int c) { ++start[c + 1]; });
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> items(start.back()), fill(start.begin(), start.end() - 1);
  for (std::uint32_t i = 0; i < n; ++i)
    grid.cells(pieces[i], margin, [&](int c) { items[fill[c]++] = i; });
  std::vector<std::uint32_t> near;
  for (std::uint32_t i = first_ray; i < n; ++i) {
    near.clear();
    grid.cells(pieces[i], margin, [&](int c) {
      for (std::uint32_t k = start[c]; k < start[c + 1]; ++k)
        if (items[k] < first_ray || items[k] > i) near.push_back(items[k]);
    });
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for (const std::uint32_t j : near)
      if (!crossPair(base, pieces, i, j, out)) return false;
  }
  return true;
}

// Does u come before w counter-clockwise from half-edge g (both strictly inside a sector
// starting at g)?
bool ccwBefore(const Subdivision::Impl& base, std::size_t g, const Vec2& u, const Vec2& w) {
  const auto half = [&](const Vec2& d) {
    const int s = base.side(g, d);
    return s > 0 ? 0 : s == 0 ? 1 : 2;  // (0, π), exactly π, (π, 2π)
  };
  const int hu = half(u), hw = half(w);
  if (hu != hw) return hu < hw;
  return sideOfLine(Vec2::Zero(), u, w) > 0;  // cross(u, w) > 0, exactly
}

// Coordinates that a curve fixes exactly: x on a vertical one with double description, y
// on a horizontal one.
void exactCoordinates(const subdivision_detail::CurveInfo& c, double& x, bool& x_known, double& y,
                      bool& y_known) {
  using C = subdivision_detail::CurveInfo;
  const bool vertical = (c.line == C::kSegment && c.from.x() == c.to.x()) ||
                        (c.line == C::kRay && c.to.x() == 0.0);
  const bool horizontal = (c.line == C::kSegment && c.from.y() == c.to.y()) ||
                          (c.line == C::kRay && c.to.y() == 0.0);
  if (!x_known && vertical) x = c.from.x() + 0.0, x_known = true;
  if (!y_known && horizontal) y = c.from.y() + 0.0, y_known = true;
}

// A curve's supporting line exactly: a point and a direction, from its double description
// or else from its exact end points.
void exactLine(const subdivision_detail::CurveInfo& c, mpq_class& px, mpq_class& py,
               mpq_class& dx, mpq_class& dy) {
  using C = subdivision_detail::CurveInfo;
  if (c.line == C::kNone) {
    const auto& a = CGAL::exact(c.a);
    const auto& b = CGAL::exact(c.b);
    px = a.x(), py = a.y();
    dx = b.x() - a.x(), dy = b.y() - a.y();
    return;
  }
  px = c.from.x(), py = c.from.y();
  c.lineDirection(dx, dy);
}

// The meet of two curves' supporting lines in rational arithmetic, rounded as the exact
// kernel rounds (CGAL::to_double of the exact value). False when the lines are parallel.
bool exactMeet(const subdivision_detail::CurveInfo& c1, const subdivision_detail::CurveInfo& c2,
               double& x, double& y) {
  mpq_class p1x, p1y, d1x, d1y, p2x, p2y, d2x, d2y;
  exactLine(c1, p1x, p1y, d1x, d1y);
  exactLine(c2, p2x, p2y, d2x, d2y);
  const mpq_class den = d1x * d2y - d1y * d2x;
  if (sgn(den) == 0) return false;
  const mpq_class t = ((p2x - p1x) * d2y - (p2y - p1y) * d2x) / den;
  x = CGAL::to_double(mpq_class(p1x + t * d1x));
  y = CGAL::to_double(mpq_class(p1y + t * d1y));
  return true;
}

// The pieces' end and crossing vertices in order along each piece, as sub-edges: edge k
// of the result runs from seq[k] to seq[k + 1] of its piece. False where two crossings on
// one piece cannot be ordered.
struct Layout {
  std::vector<std::uint32_t> first;          // per piece: its first sub-edge (CSR)
  std::vector<std::uint32_t> at;             // per crossing (2c: on p, 2c + 1: on q): sub-edge after it
  std::vector<std::uint32_t> source, target;  // per sub-edge
};

struct Mark {
  double lo, hi;
  std::uint32_t slot;  // 2c (on piece p of crossing c) or 2c + 1 (on q)
};

// Orders the crossings on piece i by their exact parameters, where their intervals
// overlap (crossings a few units of the last place apart, near a cluster of nearly
// coincident vertices). False where two coincide exactly.
bool orderExactly(const Subdivision::Impl& base, const std::vector<Piece>& pieces,
                  const std::vector<Crossing>& cross, std::vector<Mark>::iterator b,
                  std::vector<Mark>::iterator e) {
  CGAL::Protect_FPU_rounding<false> nearest;
  std::vector<std::pair<mpq_class, Mark>> exact;
  for (auto m = b; m != e; ++m) {
    const Crossing& c = cross[m->slot / 2];
    const bool on_p = m->slot % 2 == 0;
    exact.emplace_back(exactParameter(base, pieces[on_p ? c.p : c.q], pieces[on_p ? c.q : c.p]), *m);
  }
  std::sort(exact.begin(), exact.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  for (std::size_t k = 0; k + 1 < exact.size(); ++k)
    if (exact[k].first == exact[k + 1].first) return false;
  for (std::size_t k = 0; k < exact.size(); ++k)
    *(b + static_cast<std::ptrdiff_t>(k)) = exact[k].second;
  return true;
}

bool layOut(const Subdivision::Impl& base, const std::vector<Piece>& pieces,
            std::span<const VertexRay> rays, std::size_t E, const std::vector<Crossing>& cross,
            Layout& out) {
  const std::size_t P = E + rays.size(), V = base.vertexCount(), C = cross.size();
  std::vector<std::uint32_t> start(P + 1, 0);
  for (const Crossing& c : cross) ++start[c.p + 1], ++start[c.q + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<Mark> marks(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < C; ++c) {
      marks[fill[cross[c].p]++] = {cross[c].tp_lo, cross[c].tp_hi, static_cast<std::uint32_t>(2 * c)};
      marks[fill[cross[c].q]++] = {cross[c].tq_lo, cross[c].tq_hi, static_cast<std::uint32_t>(2 * c + 1)};
    }
  }
  out.first.assign(P + 1, 0);
  out.at.assign(2 * C, 0);
  out.source.clear();
  out.target.clear();
  for (std::size_t i = 0; i < P; ++i) {
    auto b = marks.begin() + start[i], e = marks.begin() + start[i + 1];
    std::sort(b, e, [](const Mark& x, const Mark& y) { return x.lo < y.lo; });
    bool ordered = true;
    for (auto m = b; m + 1 < e; ++m) ordered = ordered && m->hi < (m + 1)->lo;
    if (!ordered && !orderExactly(base, pieces, cross, b, e)) return false;
    std::uint32_t prev = i < E ? base.he_source[2 * i] : static_cast<std::uint32_t>(rays[i - E].vertex);
    for (auto m = b; m != e; ++m) {
      const auto vertex = static_cast<std::uint32_t>(V + m->slot / 2);
      out.source.push_back(prev);
      out.target.push_back(vertex);
      out.at[m->slot] = static_cast<std::uint32_t>(out.source.size());
      prev = vertex;
    }
    out.source.push_back(prev);
    out.target.push_back(i < E ? base.he_target[2 * i] : static_cast<std::uint32_t>(V + C + (i - E)));
    out.first[i + 1] = static_cast<std::uint32_t>(out.source.size());
  }
  return true;
}

// Outgoing half-edges, counter-clockwise, of every vertex (CSR into out.vertex_*). False
// where a ray's direction runs along an edge at its start.
bool rotations(Subdivision::Impl& out, const Subdivision::Impl& base,
               std::span<const VertexRay> rays, std::size_t E, const std::vector<Crossing>& cross,
               const Layout& lay) {
  const std::size_t V = base.vertexCount(), C = cross.size(), R = rays.size();
  // Rays by start vertex, with their sector there.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> starting(V);  // (sector, ray)
  for (std::size_t r = 0; r < R; ++r) {
    const auto sector = base.sectorOf(rays[r].vertex, rays[r].direction);
    if (!sector) return false;
    starting[rays[r].vertex].emplace_back(*sector, r);
  }
  const auto firstOut = [&](std::size_t piece) { return 2 * lay.first[piece]; };
  const auto lastIn = [&](std::size_t piece) { return 2 * (lay.first[piece + 1] - 1) + 1; };
  out.vertex_start.assign(V + C + R + 1, 0);
  out.vertex_out.clear();
  out.vertex_out.reserve(2 * lay.source.size());
  for (std::size_t v = 0; v < V; ++v) {
    const std::uint32_t* o = base.vertex_out.data() + base.vertex_start[v];
    const std::size_t k = base.vertex_start[v + 1] - base.vertex_start[v];
    auto& here = starting[v];
    std::sort(here.begin(), here.end(), [&](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first < b.first;
      return ccwBefore(base, o[a.first], rays[a.second].direction, rays[b.second].direction);
    });
    auto next = here.begin();
    for (std::size_t i = 0; i < k; ++i) {
      const std::uint32_t h = o[i];
      out.vertex_out.push_back(static_cast<std::uint32_t>(h % 2 == 0 ? firstOut(h / 2) : lastIn(h / 2)));
      for (; next != here.end() && next->first == i; ++next)
        out.vertex_out.push_back(static_cast<std::uint32_t>(firstOut(E + next->second)));
    }
    out.vertex_start[v + 1] = static_cast<std::uint32_t>(out.vertex_out.size());
  }
  for (std::size_t c = 0; c < C; ++c) {
    const std::uint32_t fp = 2 * lay.at[2 * c], bp = 2 * (lay.at[2 * c] - 1) + 1;
    const std::uint32_t fq = 2 * lay.at[2 * c + 1], bq = 2 * (lay.at[2 * c + 1] - 1) + 1;
    if (cross[c].turn > 0)
      out.vertex_out.insert(out.vertex_out.end(), {fp, fq, bp, bq});
    else
      out.vertex_out.insert(out.vertex_out.end(), {fp, bq, bp, fq});
    out.vertex_start[V + c + 1] = static_cast<std::uint32_t>(out.vertex_out.size());
  }
  for (std::size_t r = 0; r < R; ++r) {
    out.vertex_out.push_back(static_cast<std::uint32_t>(lastIn(E + r)));
    out.vertex_start[V + C + r + 1] = static_cast<std::uint32_t>(out.vertex_out.size());
  }
  return true;
}

// Successors and faces (the cycles of the successor map). False unless the graph is
// connected (then every face is bounded by one cycle, and the unbounded face is the one
// the first arrangement's unbounded face becomes).
bool faces(Subdivision::Impl& out, const Subdivision::Impl& base, const Layout& lay,
           std::size_t& count, std::size_t& outer) {
  const std::size_t H = out.he_source.size(), Vn = out.vertex_start.size() - 1;
  std::vector<std::uint32_t> pos(H);
  for (std::size_t v = 0; v < Vn; ++v)
    for (std::uint32_t k = out.vertex_start[v]; k < out.vertex_start[v + 1]; ++k)
      pos[out.vertex_out[k]] = k - out.vertex_start[v];
  out.he_next.assign(H, 0);
  for (std::size_t h = 0; h < H; ++h) {
    const std::size_t t = out.he_target[h], first = out.vertex_start[t];
    const std::size_t deg = out.vertex_start[t + 1] - first;
    out.he_next[h] = out.vertex_out[first + (pos[h ^ 1u] + deg - 1) % deg];
  }
  constexpr std::uint32_t kUnset = std::numeric_limits<std::uint32_t>::max();
  out.he_face.assign(H, kUnset);
  count = 0;
  for (std::size_t h = 0; h < H; ++h) {
    if (out.he_face[h] != kUnset) continue;
    std::size_t g = h, guard = 0;
    do {
      out.he_face[g] = static_cast<std::uint32_t>(count);
      g = out.he_next[g];
      if (++guard > H) return false;
    } while (g != h);
    ++count;
  }
  // Euler: a connected plane graph has E − V + 2 faces, one cycle each; more cycles mean
  // more components (a face with a hole).
  if (count + Vn != H / 2 + 2) return false;
  outer = kUnset;
  for (std::size_t hb = 0; hb < base.he_face.size(); ++hb) {
    if (!base.face_unbounded[base.he_face[hb]]) continue;
    const std::size_t sub = 2 * lay.first[hb / 2] + (hb & 1u);
    if (outer == kUnset) outer = out.he_face[sub];
    if (out.he_face[sub] != outer) return false;
  }
  return outer != kUnset;
}

// Labels, region sides and curves of the edges; rounded and exact points of the vertices.
void cellData(Subdivision::Impl& out, const Subdivision::Impl& base,
              std::span<const VertexRay> rays, std::size_t E, const std::vector<Crossing>& cross,
              const Layout& lay) {
  const std::size_t V = base.vertexCount(), C = cross.size(), R = rays.size();
  const std::size_t En = lay.source.size(), regions = out.regions;
  const auto rayCurve = [&](std::size_t r) { return static_cast<std::uint32_t>(base.curves.size() + r); };
  const auto curveOf = [&](std::size_t piece) {
    return piece < E ? base.edge_curve[piece] : rayCurve(piece - E);
  };
  out.edge_curve.assign(En, 0);
  out.edge_along.assign(En, 1);
  out.region_side.assign(En * regions, 0);
  out.edge_label_start.assign(En + 1, 0);
  out.edge_labels.clear();
  for (std::size_t i = 0; i < E + R; ++i) {
    for (std::uint32_t k = lay.first[i]; k < lay.first[i + 1]; ++k) {
      out.edge_curve[k] = curveOf(i);
      if (i < E) {
        out.edge_along[k] = base.edge_along[i];
        std::copy_n(base.region_side.begin() + static_cast<std::ptrdiff_t>(i * regions), regions,
                    out.region_side.begin() + static_cast<std::ptrdiff_t>(k * regions));
        out.edge_labels.insert(out.edge_labels.end(), base.edge_labels.begin() + base.edge_label_start[i],
                               base.edge_labels.begin() + base.edge_label_start[i + 1]);
      } else {
        out.edge_labels.push_back(rays[i - E].label);
      }
      out.edge_label_start[k + 1] = static_cast<std::uint32_t>(out.edge_labels.size());
    }
  }
  out.points.assign(base.points.begin(), base.points.end());
  out.rounded.assign(base.rounded.begin(), base.rounded.end());
  out.points.resize(V + C + R);
  out.deferred.assign(V + C + R, 0);
  out.meets.assign(V + C + R, {0, 0});
  for (std::size_t c = 0; c < C; ++c) {
    const std::size_t v = V + c;
    const auto& c1 = out.curves[curveOf(cross[c].p)];
    const auto& c2 = out.curves[curveOf(cross[c].q)];
    out.meets[v] = {curveOf(cross[c].p), curveOf(cross[c].q)};
    out.deferred[v] = 1;
    double x = 0.0, y = 0.0;
    bool xk = false, yk = false;
    exactCoordinates(c1, x, xk, y, yk);
    exactCoordinates(c2, x, xk, y, yk);
    if (!(xk && yk)) subdivision_detail::roundedMeet(c1, &c2, x, y, xk, yk);
    if (!(xk && yk)) {
      double ex = 0.0, ey = 0.0;
      if (exactMeet(c1, c2, ex, ey)) {
        if (!xk) x = ex;
        if (!yk) y = ey;
        xk = yk = true;
      }
    }
    out.rounded.push_back(xk && yk ? Vec2(x, y) : cg::toVec(out.exactPoint(v)));
  }
  for (std::size_t r = 0; r < R; ++r) {
    const std::size_t v = V + C + r;
    const auto& c = out.curves[rayCurve(r)];
    out.points[v] = c.b;
    double x = 0.0, y = 0.0;
    bool xk = false, yk = false;
    subdivision_detail::roundedMeet(c, nullptr, x, y, xk, yk);
    if (!(xk && yk) && c.line == subdivision_detail::CurveInfo::kRay) {
      // A cancellation (a ray that ends near a zero coordinate): from + length · to exactly.
      const mpq_class len(c.length);
      if (!xk) x = CGAL::to_double(mpq_class(mpq_class(c.from.x()) + len * mpq_class(c.to.x())));
      if (!yk) y = CGAL::to_double(mpq_class(mpq_class(c.from.y()) + len * mpq_class(c.to.y())));
      xk = yk = true;
    }
    out.rounded.push_back(xk && yk ? Vec2(x, y) : cg::toVec(c.b));
  }
}

bool assemble(Subdivision::Impl& out, const Subdivision::Impl& base,
              const std::vector<Piece>& pieces, std::span<const VertexRay> rays, std::size_t E,
              const std::vector<Crossing>& cross) {
  Layout lay;
  if (!layOut(base, pieces, rays, E, cross, lay)) return false;
  const std::size_t En = lay.source.size();
  out.he_source.assign(2 * En, 0);
  out.he_target.assign(2 * En, 0);
  for (std::size_t k = 0; k < En; ++k) {
    out.he_source[2 * k] = out.he_target[2 * k + 1] = lay.source[k];
    out.he_target[2 * k] = out.he_source[2 * k + 1] = lay.target[k];
  }
  if (!rotations(out, base, rays, E, cross, lay)) return false;
  std::size_t count = 0, outer = 0;
  if (!faces(out, base, lay, count, outer)) return false;
  out.face_unbounded.assign(count, 0);
  out.face_unbounded[outer] = 1;
  cellData(out, base, rays, E, cross, lay);
  out.finishCells(count, outer);
  return true;
}

}  // namespace

bool Subdivision::Impl::insertRays(const Impl& base, std::span<const VertexRay> rays) {
  const std::size_t V = base.vertexCount(), E = base.he_source.size() / 2, R = rays.size();
  if (E == 0 || base.mode != SubdivisionMode::kFiltered) return false;
  for (std::size_t v = 0; v < V; ++v)
    if (base.vertex_start[v + 1] == base.vertex_start[v]) return false;  // an isolated vertex
  if (E + R >= (1u << 30) / 2) return false;

  // Pieces and their crossings, certified in interval arithmetic.
  std::vector<Piece> pieces;
  pieces.reserve(E + R);
  std::vector<Crossing> cross;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    std::vector<IPoint> at(V);
    for (std::size_t v = 0; v < V; ++v) {
      const auto& a = CGAL::approx(base.exactPoint(v));
      at[v] = {a.x(), a.y()};
    }
    for (std::size_t e = 0; e < E; ++e) {
      const std::uint32_t s = base.he_source[2 * e], t = base.he_target[2 * e];
      pieces.push_back(makePiece(at[s], at[t], s, t));
    }
    for (const VertexRay& r : rays) {
      const IPoint& p = at[r.vertex];
      const Interval len(r.length);
      const IPoint end{p.x + len * Interval(r.direction.x()), p.y + len * Interval(r.direction.y())};
      pieces.push_back(makePiece(p, end, static_cast<std::uint32_t>(r.vertex), kNoVertex));
      pieces.back().direction = r.direction;
      pieces.back().far = &curves[base.curves.size() + (&r - rays.data())].b;
    }
    if (!crossings(base, pieces, static_cast<std::uint32_t>(E), cross)) return false;
  }
  if (deadline && std::chrono::steady_clock::now() > *deadline) throw SubdivisionCancelled();
  return assemble(*this, base, pieces, rays, E, cross);
}

}  // namespace viscon
