// Plain-text descriptions of plans for the terminal and the report. A step's action and
// termination are described once, with the prepared plan every executor runs
// (viscon/sim/prepared_plan.h: describeAction, describeTermination).
#pragma once

#include <string>
#include <vector>

#include "viscon/planning/plan.h"
#include "viscon/sim/prepared_plan.h"

namespace viscon::app {

/// "preimage area 0.123 m^2" (kMove) or "preimage length 0.12 m" (1-D preimages).
std::string describePreimage(const PlanStep& step);
/// "ACTION, until TERMINATION (PREIMAGE)".
std::string describeStep(const PlanStep& step);
/// "force,position,vision".
std::string sensingList(const std::vector<Sensing>& sensing);

}  // namespace viscon::app
