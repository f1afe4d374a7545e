// Exact fall-backs of the floating-point filters in predicates.cpp. They live in the CGAL
// translation unit so that no other file of the module needs CGAL's headers.
#pragma once

#include "viscon/common/types.h"

namespace viscon::detail {

/// Exact sign of cross(b − a, c − a) in rational arithmetic.
int exactOrientation(const Vec2& a, const Vec2& b, const Vec2& c);
/// Exact sign of cross(d, a − p) in rational arithmetic.
int exactSideOfLine(const Vec2& p, const Vec2& d, const Vec2& a);

}  // namespace viscon::detail
