// The plan file (DESIGN §8, format viscon-plan/1): self-contained, so that any executor
// can run it against its scene.
#pragma once

#include <string>

#include "viscon/planning/plan.h"

namespace viscon {

/// The plan as JSON text (pretty-printed, two-space indent). Coordinates are written with
/// 17 significant digits, so reading them back gives the same doubles.
std::string planToJson(const Plan& plan);
/// Writes planToJson(plan) to `path` (InputError if the file cannot be written).
void writePlanFile(const Plan& plan, const std::string& path);

}  // namespace viscon
