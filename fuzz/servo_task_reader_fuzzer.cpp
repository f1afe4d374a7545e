// libFuzzer target for the servo task reader (docs/SERVO_TASKS.md): any input must either
// parse into a task whose validate() holds or throw viscon::InputError; anything else (a
// crash, another exception such as one of yaml-cpp's, a huge allocation, a leak, undefined
// behaviour) is a bug.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "viscon/common/error.h"
#include "viscon/servo/servo_task.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::optional<viscon::ServoTask> task;
  try {
    task = viscon::parseServoTask(text, "fuzz.yaml");
  } catch (const viscon::InputError&) {
    return 0;  // expected for malformed input
  }
  // What the reader accepted must be valid: an InputError here escapes and is reported.
  task->validate();
  return 0;
}
