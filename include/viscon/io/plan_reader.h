// Reading and validating plan files (DESIGN §8, format viscon-plan/1): the inverse of
// planToJson (io/plan_json.h).
#pragma once

#include <string>
#include <string_view>

#include "viscon/planning/plan.h"

namespace viscon {

/// Parses and fully validates the plan in `json_text`; `source` names it in messages
/// (usually the file name). Throws InputError whose message reads "SOURCE: KEY: problem;
/// expected FORM" (KEY a path such as steps[1].terminate.on), or "SOURCE:LINE:COL:
/// malformed JSON: ..." for a syntax error, for: a value that is not an object, a format
/// other than "viscon-plan/1", a missing required key (scene, status, sensing, steps, and
/// per step action, terminate, expected, and the keys its action and predicate need), a
/// value of the wrong type or out of range (a zero or non-finite velocity, a cone_deg outside
/// [0, 90)), an unknown status, sensing, action, direction or terminate.on, the predicate
/// `time` (which Plan cannot hold), and an invalid polygon in a region. Unknown keys are
/// ignored (preimage_area and preimage_length are derived from the preimage, a
/// visual_compliant step's `target` from its expected set; a target [x, y] is validated).
///
/// Round trip: parsePlanJson(planToJson(p)) has p's status, scene, sensing, planning_ms,
/// message, backprojections and steps; regions are the same point sets (their polygons are
/// rebuilt from the rounded vertices the file lists). Plan::levels is not in the file (0).
Plan parsePlanJson(std::string_view json_text, const std::string& source);

/// Reads the file at `path` (InputError when it cannot be read) and parses it.
Plan readPlanFile(const std::string& path);

}  // namespace viscon
