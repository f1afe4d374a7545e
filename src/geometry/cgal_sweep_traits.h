// Module-internal: arrangement traits for Subdivision's sweep that decide the degenerate
// cases of the common input without evaluating exact numbers. Included only by
// cgal_subdivision.cpp.
//
// Over Epeck every predicate is first evaluated in interval arithmetic, and only an
// uncertain interval forces the exact (GMP) evaluation. Most uncertain cases in a sweep
// are exact identities, not near misses: an intersection point compared with itself as
// an event, tested against a curve it was constructed on, or the common end point of two
// curves recomputed as their "intersection". In the backprojection's arrangement (a ray
// from every vertex) those identities are the bulk of the work, so these traits settle
// them combinatorially:
// - two points are equal when they share one representation, or both are doubles
//   (single-value intervals) and equal;
// - a point constructed as the intersection of the supporting lines of input curves i and
//   j lies on every curve piece that carries label i or j;
// - two pieces that share an end point and are not collinear meet only there;
// - the supporting lines of input curves i and j meet in one point, constructed once and
//   shared by every later intersection of their pieces (so the event queue sees one
//   representation).
// Everything else goes to the exact kernel unchanged. The state lives in the traits
// object of one sweep (one Subdivision construction, one thread).
#pragma once

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cgal_bridge.h"

namespace viscon::cg {

using SegmentTraits = CGAL::Arr_segment_traits_2<Kernel>;
using CurveTraits = CGAL::Arr_consolidated_curve_data_traits_2<SegmentTraits, int>;

class SweepTraits : public CurveTraits {
 public:
  using Base = CurveTraits;
  using Point_2 = Base::Point_2;
  using X_monotone_curve_2 = Base::X_monotone_curve_2;
  using Multiplicity = Base::Multiplicity;

  // Both coordinates are doubles (their interval approximations are single values).
  static bool isDoublePoint(const Point_2& p) {
    const auto& a = CGAL::approx(p);
    return a.x().is_point() && a.y().is_point();
  }
  // True only when p = q is certain without exact arithmetic (false: not known).
  static bool surelyEqual(const Point_2& p, const Point_2& q) {
    if (CGAL::identical(p, q)) return true;
    if (!isDoublePoint(p) || !isDoublePoint(q)) return false;
    const auto &a = CGAL::approx(p), &b = CGAL::approx(q);
    return a.x().inf() == b.x().inf() && a.y().inf() == b.y().inf();
  }

  class Compare_xy_2 {
   public:
    explicit Compare_xy_2(const SweepTraits& t) : t_(t) {}
    CGAL::Comparison_result operator()(const Point_2& p, const Point_2& q) const {
      if (surelyEqual(p, q)) return CGAL::EQUAL;
      return t_.Base::compare_xy_2_object()(p, q);
    }

   private:
    const SweepTraits& t_;
  };
  Compare_xy_2 compare_xy_2_object() const { return Compare_xy_2(*this); }

  class Compare_x_2 {
   public:
    explicit Compare_x_2(const SweepTraits& t) : t_(t) {}
    CGAL::Comparison_result operator()(const Point_2& p, const Point_2& q) const {
      if (surelyEqual(p, q)) return CGAL::EQUAL;
      return t_.Base::compare_x_2_object()(p, q);
    }

   private:
    const SweepTraits& t_;
  };
  Compare_x_2 compare_x_2_object() const { return Compare_x_2(*this); }

  class Equal_2 {
   public:
    explicit Equal_2(const SweepTraits& t) : t_(t) {}
    bool operator()(const Point_2& p, const Point_2& q) const {
      return surelyEqual(p, q) || t_.Base::equal_2_object()(p, q);
    }
    bool operator()(const X_monotone_curve_2& a, const X_monotone_curve_2& b) const {
      return t_.Base::equal_2_object()(a, b);
    }

   private:
    const SweepTraits& t_;
  };
  Equal_2 equal_2_object() const { return Equal_2(*this); }

  class Compare_y_at_x_2 {
   public:
    explicit Compare_y_at_x_2(const SweepTraits& t) : t_(t) {}
    // Precondition (as for the base): p is in the x-range of cv.
    CGAL::Comparison_result operator()(const Point_2& p, const X_monotone_curve_2& cv) const {
      if (surelyEqual(p, cv.left()) || surelyEqual(p, cv.right()) || t_.onSupport(p, cv))
        return CGAL::EQUAL;
      return t_.Base::compare_y_at_x_2_object()(p, cv);
    }

   private:
    const SweepTraits& t_;
  };
  Compare_y_at_x_2 compare_y_at_x_2_object() const { return Compare_y_at_x_2(*this); }

  class Intersect_2 {
   public:
    explicit Intersect_2(const SweepTraits& t) : t_(t) {}
    template <typename OutputIterator>
    OutputIterator operator()(const X_monotone_curve_2& c1, const X_monotone_curve_2& c2,
                              OutputIterator oi) const {
      using Hit = std::pair<Point_2, Multiplicity>;
      using Result = boost::variant<Hit, X_monotone_curve_2>;
      if (const Point_2* common = t_.commonEnd(c1, c2)) {
        *oi++ = Result(Hit(*common, 1));
        return oi;
      }
      const std::uint64_t key = lineKey(c1, c2);
      if (const auto it = t_.meet_.find(key); it != t_.meet_.end()) {
        // The supporting lines meet only there: the pieces meet there or nowhere.
        if (t_.inRange(c1, it->second) && t_.inRange(c2, it->second))
          *oi++ = Result(Hit(it->second, 1));
        return oi;
      }
      std::vector<Result> found;
      t_.Base::intersect_2_object()(c1, c2, std::back_inserter(found));
      if (found.size() == 1) {
        if (const Hit* p = boost::get<Hit>(&found.front())) {
          t_.meet_.emplace(key, p->first);
          t_.origin_.emplace(p->first.id(), key);
        }
      }
      for (Result& r : found) *oi++ = std::move(r);
      return oi;
    }

   private:
    const SweepTraits& t_;
  };
  Intersect_2 intersect_2_object() const { return Intersect_2(*this); }

 private:
  static int firstLabel(const X_monotone_curve_2& cv) { return *cv.data().begin(); }
  static std::uint64_t lineKey(const X_monotone_curve_2& c1, const X_monotone_curve_2& c2) {
    auto i = static_cast<std::uint32_t>(firstLabel(c1));
    auto j = static_cast<std::uint32_t>(firstLabel(c2));
    if (i > j) std::swap(i, j);
    return (static_cast<std::uint64_t>(i) << 32) | j;
  }

  // Was p constructed on the supporting line of one of cv's input curves?
  bool onSupport(const Point_2& p, const X_monotone_curve_2& cv) const {
    const auto it = origin_.find(p.id());
    if (it == origin_.end()) return false;
    const auto i = static_cast<int>(it->second >> 32), j = static_cast<int>(it->second & 0xffffffffu);
    for (auto d = cv.data().begin(); d != cv.data().end(); ++d)
      if (*d == i || *d == j) return true;
    return false;
  }

  // Is p in the closed range of the piece cv (p on its supporting line)?
  bool inRange(const X_monotone_curve_2& cv, const Point_2& p) const {
    const Compare_xy_2 xy(*this);
    const Compare_x_2 x(*this);
    if (cv.is_vertical()) return xy(cv.left(), p) != CGAL::LARGER && xy(p, cv.right()) != CGAL::LARGER;
    return x(cv.left(), p) != CGAL::LARGER && x(p, cv.right()) != CGAL::LARGER;
  }

  // The common end point of two pieces that meet only there (not collinear), else null.
  const Point_2* commonEnd(const X_monotone_curve_2& c1, const X_monotone_curve_2& c2) const {
    const Point_2* ends1[2] = {&c1.left(), &c1.right()};
    const Point_2* ends2[2] = {&c2.left(), &c2.right()};
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) {
        if (!surelyEqual(*ends1[a], *ends2[b])) continue;
        const Point_2& other = *ends2[1 - b];
        if (CGAL::orientation(c1.left(), c1.right(), other) == CGAL::COLLINEAR) return nullptr;
        return ends1[a];
      }
    }
    return nullptr;
  }

  // Intersection points of supporting lines by line pair, and the line pair by point.
  mutable std::unordered_map<std::uint64_t, Point_2> meet_;
  mutable std::unordered_map<Point_2::Id_type, std::uint64_t> origin_;
};

}  // namespace viscon::cg
