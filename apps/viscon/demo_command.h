// `viscon demo`: the paper's experiments end to end, with an HTML report.
#pragma once

#include <cstdint>
#include <string>

namespace viscon::app {

struct DemoArgs {
  std::string out = "out/demo";  ///< output folder (created)
  /// Folder with fig3.yaml and fig4.yaml (and the servo examples); empty: "examples" in
  /// the current folder, else the source tree's examples/.
  std::string examples;
  std::size_t trials = 10000;       ///< model-world Monte Carlo trials per plan
  std::size_t physics_trials = 20;  ///< physics-world trials per plan (when available)
  std::size_t puma_trials = 5;      ///< PUMA trials of fig3's vision + force plan (0: none)
  std::uint64_t seed = 1;
  double timeout_s = 60.0;  ///< planning budget per plan
  bool quiet = false;       ///< no progress on stderr
};

/// Draws Figs. 1 and 2; plans fig3 and fig4 with vision + force and force only; draws
/// Figs. 3 and 4; simulates every found plan in the model world (and the physics world
/// when the build has one); runs the servo examples (when the build has a runner); writes
/// OUT/report.html, the PNGs and SVGs, the plan and results files; prints a summary table.
/// Returns 0, or 4 when some model-world trial of a found plan failed, 1 when the Fig. 1
/// or Fig. 2 check failed. Throws InputError for bad input (a missing example file).
int runDemo(const DemoArgs& args);

}  // namespace viscon::app
