// Small validation helpers for user input. Each throws viscon::InputError with a message
// that names the input (`what`) and the expected form.
#pragma once

#include <string>
#include <string_view>

#include "viscon/common/types.h"

namespace viscon {

/// Throws InputError unless `value` is finite.
void requireFinite(double value, std::string_view what);
/// Throws InputError unless every component of `v` is finite.
void requireFinite(const Vec2& v, std::string_view what);
void requireFinite(const Vec3& v, std::string_view what);
/// Throws InputError unless `value` is finite and > 0.
void requirePositive(double value, std::string_view what);
/// Formats a number with 10 significant digits ("%.10g").
std::string format(double v);
/// Formats a vector as "(x, y[, z])" with enough digits to be read back.
std::string format(const Vec2& v);
std::string format(const Vec3& v);

}  // namespace viscon
