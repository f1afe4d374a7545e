// libFuzzer target for the plan reader (format viscon-plan/1): any input must either parse
// into a validated Plan or throw viscon::InputError; anything else (a crash, another
// exception such as one of nlohmann::json's, a leak, undefined behaviour) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "viscon/common/error.h"
#include "viscon/io/plan_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const viscon::Plan plan = viscon::parsePlanJson(text, "fuzz.json");
    (void)plan;
  } catch (const viscon::InputError&) {
    // Expected for malformed input.
  }
  return 0;
}
