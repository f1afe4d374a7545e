// `viscon plan`: plan a scene by preimage back-chaining; summary, plan JSON and pictures.
#pragma once

#include <string>

namespace viscon::app {

struct PlanArgs {
  std::string scene;    ///< scene file (YAML)
  std::string sensing;  ///< comma-separated override, e.g. "force,position"; empty: scene's
  std::string json;     ///< plan JSON output; empty: none
  std::string svg;      ///< picture outputs; empty: none
  std::string png;
  double timeout_s = 60.0;
  int beam = 0;          ///< 0: exhaustive (PlannerOptions::beam)
  int directions = 32;
  int max_level_nodes = 2000;
  double margin_deg = 0.5;  ///< PlannerOptions::robust_margin_deg
  bool quiet = false;
  bool vision_force = false;  ///< also report the Fig. 4 one-step preimage comparison
};

/// Returns 0 when a plan was found, 3 when none (with the status and reason printed);
/// throws InputError for bad input (the caller maps it to 2).
int runPlan(const PlanArgs& args);

}  // namespace viscon::app
