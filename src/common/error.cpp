#include "viscon/common/error.h"

namespace viscon::detail {

void throwInternal(const char* condition, const char* file, int line,
                   const std::string& message) {
  std::string text = "viscon internal error: check '";
  text.append(condition).append("' failed at ").append(file);
  text.append(":").append(std::to_string(line)).append(": ").append(message);
  throw InternalError(text);
}

}  // namespace viscon::detail
