// Test helper: how many Monte Carlo trials a heavy test runs. The normal build runs the
// figure the test states; a slow build (the sanitizer build, `make asan`) lowers it with an
// environment variable: VISCON_MODEL_TRIALS for the model world, VISCON_PHYSICS_TRIALS for
// the physics world. What the trials cover (the code paths) is the same either way.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace viscon::test {

/// `normal`, or the positive integer in the environment variable `variable` when that is
/// set (then at most `normal`). Throws std::invalid_argument on a value that is not a
/// positive integer, so that a typo in a CI setting fails the test instead of being ignored.
inline std::size_t trialsFrom(const char* variable, std::size_t normal) {
  const char* text = std::getenv(variable);
  if (text == nullptr || *text == '\0') return normal;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(text, &end, 10);
  if (*end != '\0' || n == 0 || text[0] == '-')
    throw std::invalid_argument(std::string(variable) + "=" + text +
                                ": expected a positive number of trials");
  return n < normal ? static_cast<std::size_t>(n) : normal;
}

/// Model-world trials: `normal` unless VISCON_MODEL_TRIALS lowers it.
inline std::size_t modelTrials(std::size_t normal) {
  return trialsFrom("VISCON_MODEL_TRIALS", normal);
}

/// Physics-world trials: `normal` unless VISCON_PHYSICS_TRIALS lowers it.
inline std::size_t physicsTrials(std::size_t normal) {
  return trialsFrom("VISCON_PHYSICS_TRIALS", normal);
}

}  // namespace viscon::test
