// Plain-text descriptions of plans for the terminal and the report.
#pragma once

#include <string>
#include <vector>

#include "viscon/planning/plan.h"

namespace viscon::app {

/// The action: "move v* = (x, y)", "Type II along A away from the camera", "goal-driven
/// vision + force".
std::string describeAction(const PlanStep& step);
/// The termination predicate: "first contact", "sticking", "crossing visual surface A", ...
std::string describeTermination(const PlanStep& step);
/// "preimage area 0.123 m^2" (kMove) or "preimage length 0.12 m" (1-D preimages).
std::string describePreimage(const PlanStep& step);
/// "ACTION, until TERMINATION (PREIMAGE)".
std::string describeStep(const PlanStep& step);
/// "force,position,vision".
std::string sensingList(const std::vector<Sensing>& sensing);

}  // namespace viscon::app
