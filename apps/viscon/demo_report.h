// What `viscon demo` computed, and the HTML report and terminal summary made from it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "demo_extensions.h"
#include "viscon/planning/plan.h"
#include "viscon/planning/planner.h"
#include "viscon/planning/vision_force_preimage.h"
#include "viscon/sim/monte_carlo.h"
#include "viscon/viz/canvas.h"
#include "viscon/viz/paper_figures.h"

namespace viscon::app {

/// One planner run of the demo and what was done with its plan.
struct DemoPlanRun {
  std::string key;      ///< "fig3.vision", "fig4.force": names files and report keys
  std::string scene;    ///< scene name
  std::string sensing;  ///< "vision + force" or "force only"
  Plan plan;
  std::string plan_file;                     ///< written plan JSON (relative to the output folder)
  std::optional<MonteCarloResults> model;    ///< model-world trials (found plans)
  std::string model_file;                    ///< its results JSON
  std::optional<MonteCarloResults> physics;  ///< physics-world trials, when run
  std::string physics_file;                  ///< their results JSON
  std::string physics_note;                  ///< why not, when not
};

/// A picture of the demo: inlined in the report, also written as PNG and SVG.
struct DemoFigure {
  std::string id;  ///< "fig1", ...: the file stem and the report's figure id
  std::string caption;
  Canvas canvas;
};

struct DemoResults {
  std::vector<DemoPlanRun> plans;
  RuledSurfaceCheck fig1;
  CorrectionCheck fig2;
  std::optional<VisionForcePreimage> fig4;
  std::vector<DemoFigure> figures;
  std::optional<PumaPlanRun> puma;  ///< the PUMA executing fig3's vision + force plan
  std::string puma_note;            ///< why not, when not
  /// Trial 0's camera views on the PUMA (PumaPlanRun::frames): file name, PNG bytes.
  std::vector<std::pair<std::string, std::string>> puma_frames;
  std::optional<std::vector<ServoExampleRun>> servo;
  std::string servo_note;
  std::vector<std::pair<std::string, double>> phases;  ///< name, wall seconds
  double total_s = 0;
  std::size_t trials = 0, physics_trials = 0, puma_trials = 0;
  std::uint64_t seed = 0;
  std::string machine;  ///< one line: cores, OS
  std::string command;  ///< the command line that made it

  const DemoPlanRun* find(const std::string& key) const;
};

/// The report page (self-contained HTML with inline SVG and tables).
std::string reportHtml(const DemoResults& results);
/// The summary table printed at the end.
std::string summaryTable(const DemoResults& results);

}  // namespace viscon::app
