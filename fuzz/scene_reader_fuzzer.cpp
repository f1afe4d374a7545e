// libFuzzer target for the scene reader: any input must either parse or throw
// viscon::InputError; anything else (a crash, another exception, a leak, undefined
// behaviour) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "viscon/common/error.h"
#include "viscon/io/scene_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const viscon::SceneReadResult r = viscon::parseScene(text, "fuzz.yaml");
    (void)r;
  } catch (const viscon::InputError&) {
    // Expected for malformed input.
  }
  return 0;
}
