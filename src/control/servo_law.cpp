#include "viscon/control/servo_law.h"

namespace viscon {

std::string_view toString(LawStatus status) {
  switch (status) {
    case LawStatus::kRunning:
      return "running";
    case LawStatus::kDone:
      return "done";
    case LawStatus::kNoImage:
      return "no image";
    case LawStatus::kDegenerate:
      return "degenerate";
  }
  return "unknown";
}

}  // namespace viscon
