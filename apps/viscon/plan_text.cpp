#include "plan_text.h"

#include <cstdio>

#include "viscon/common/check.h"

namespace viscon::app {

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
