// Error handling in three tiers (see docs/ERRORS.md):
//   VISCON_ASSERT(cond)       internal assert, compiled out with NDEBUG;
//   VISCON_CHECK(cond, msg)   always-on check of an internal invariant (throws InternalError);
//   throw InputError(...)     bad user input; the message names what is wrong.
#pragma once

#include <cassert>
#include <stdexcept>
#include <string>

namespace viscon {

/// Thrown for bad user input: a malformed file, an invalid camera, a degenerate feature,
/// a point behind the camera. The message names the input (file, key or argument), what
/// was wrong with it and the expected form.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Thrown when an internal invariant is broken: a bug in viscon, never the user's fault.
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

namespace detail {
[[noreturn]] void throwInternal(const char* condition, const char* file, int line,
                                const std::string& message);
}  // namespace detail

}  // namespace viscon

#define VISCON_ASSERT(cond) assert(cond)

#define VISCON_CHECK(cond, message)                                          \
  do {                                                                       \
    if (!(cond)) ::viscon::detail::throwInternal(#cond, __FILE__, __LINE__, \
                                                 (message));                 \
  } while (false)
