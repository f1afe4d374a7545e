#include "integer_option.h"

#include <charconv>

namespace viscon::app {

std::uint64_t parseIntegerOption(const std::string& flag, const std::string& text,
                                 std::uint64_t lo, std::uint64_t hi) {
  const std::string expected =
      "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" +
      text + "'";
  const bool negative = !text.empty() && text[0] == '-';
  const char* first = text.data() + (!text.empty() && (negative || text[0] == '+') ? 1 : 0);
  const char* last = text.data() + text.size();
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(first, last, v);
  if (first == last || end != last || (ec != std::errc() && ec != std::errc::result_out_of_range))
    throw CLI::ValidationError(flag, expected);
  const bool out = ec == std::errc::result_out_of_range || (negative && v != 0) || v < lo || v > hi;
  if (out) throw CLI::ValidationError(flag, expected + " (out of range)");
  return v;
}

}  // namespace viscon::app
