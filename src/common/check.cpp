#include "viscon/common/check.h"

#include <cmath>
#include <cstdio>

#include "viscon/common/error.h"

namespace viscon {

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void requireFinite(double value, std::string_view what) {
  if (!std::isfinite(value))
    throw InputError(std::string(what) + ": expected a finite number, got " + format(value));
}

void requireFinite(const Vec2& v, std::string_view what) {
  if (!v.allFinite())
    throw InputError(std::string(what) + ": expected finite coordinates, got " + format(v));
}

void requireFinite(const Vec3& v, std::string_view what) {
  if (!v.allFinite())
    throw InputError(std::string(what) + ": expected finite coordinates, got " + format(v));
}

void requirePositive(double value, std::string_view what) {
  if (!std::isfinite(value) || !(value > 0.0))
    throw InputError(std::string(what) + ": expected a finite number > 0, got " + format(value));
}

// Built with append(): GCC 12 warns falsely (-Wrestrict) on chains of operator+.
std::string format(const Vec2& v) {
  std::string s = "(";
  s.append(format(v.x())).append(", ").append(format(v.y())).append(")");
  return s;
}

std::string format(const Vec3& v) {
  std::string s = "(";
  s.append(format(v.x())).append(", ").append(format(v.y())).append(", ").append(format(v.z()));
  return s.append(")");
}

}  // namespace viscon
