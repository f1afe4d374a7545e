// Integer command-line options with a stated range. CLI11 would wrap "-5" given to an
// unsigned option to 2^64 − 5 and refuse "99999999999999999999" without saying the range,
// so the option's text is parsed here and every value outside [lo, hi] is refused.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace viscon::app {

/// Parses `text` as a decimal integer in [lo, hi] (an optional '+', no sign for
/// negatives: every range here starts at 0 or above). Throws CLI::ValidationError
/// "FLAG: expected an integer in [LO, HI], got 'TEXT'".
std::uint64_t parseIntegerOption(const std::string& flag, const std::string& text,
                                 std::uint64_t lo, std::uint64_t hi);

/// Adds option `flag` to `app`: an integer in [lo, hi] stored in `target` (whose value is
/// shown as the default). The range is appended to `help`.
template <class T>
CLI::Option* addIntegerOption(CLI::App* app, const std::string& flag, T& target,
                              std::uint64_t lo, std::uint64_t hi, const std::string& help) {
  const std::string range = " [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  CLI::Option* o = app->add_option_function<std::string>(
      flag,
      [&target, flag, lo, hi](const std::string& text) {
        target = static_cast<T>(parseIntegerOption(flag, text, lo, hi));
      },
      help + range);
  o->type_name("INT")->default_str(std::to_string(target));
  return o;
}

}  // namespace viscon::app
