#include "viscon/common/check.h"

#include <cmath>
#include <cstdio>

#include "viscon/common/error.h"

namespace viscon {

namespace {
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
}  // namespace

void requireFinite(double value, std::string_view what) {
  if (!std::isfinite(value))
    throw InputError(std::string(what) + ": expected a finite number, got " + num(value));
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
    throw InputError(std::string(what) + ": expected a finite number > 0, got " + num(value));
}

// Built with append(): GCC 12 warns falsely (-Wrestrict) on chains of operator+.
std::string format(const Vec2& v) {
  std::string s = "(";
  s.append(num(v.x())).append(", ").append(num(v.y())).append(")");
  return s;
}

std::string format(const Vec3& v) {
  std::string s = "(";
  s.append(num(v.x())).append(", ").append(num(v.y())).append(", ").append(num(v.z()));
  return s.append(")");
}

}  // namespace viscon
