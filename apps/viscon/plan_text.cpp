#include "plan_text.h"

#include <cstdio>

#include "viscon/common/check.h"

namespace viscon::app {

std::string describeAction(const PlanStep& s) {
  switch (s.action) {
    case PlanStep::Action::kMove:
      return "move v* = " + format(s.velocity);
    case PlanStep::Action::kVisualCompliant:
      return "goal-driven vision + force: keep the contact, drive P\u0302's image to the goal's";
    case PlanStep::Action::kAlongSurface:
      break;
  }
  return std::string("Type II along surface ") + s.surface +
         (s.toward_camera ? " toward" : " away from") + " the camera";
}

std::string describeTermination(const PlanStep& s) {
  switch (s.stop) {
    case StopOn::kContact:
      return s.stop_normal.norm() > 0 ? "contact with sensed normal " + format(s.stop_normal)
                                      : "first contact";
    case StopOn::kStick:
      return "sticking";
    case StopOn::kCrossing:
      return "crossing visual surface " + s.stop_surface;
    case StopOn::kRegion:
      return "sensed position in a region";
    case StopOn::kRelease:
      return "contact is lost";
  }
  return "?";
}

std::string describePreimage(const PlanStep& s) {
  char size[64];
  if (s.action == PlanStep::Action::kMove)
    std::snprintf(size, sizeof size, "preimage area %.4g m^2", s.preimageSize());
  else
    std::snprintf(size, sizeof size, "preimage length %.4g m", s.preimageSize());
  return size;
}

std::string describeStep(const PlanStep& s) {
  return describeAction(s) + ", until " + describeTermination(s) + " (" + describePreimage(s) + ")";
}

std::string sensingList(const std::vector<Sensing>& sensing) {
  std::string out;
  for (const Sensing s : sensing) {
    if (!out.empty()) out += ',';
    out += toString(s);
  }
  return out;
}

}  // namespace viscon::app
