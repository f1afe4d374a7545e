// The library calls behind the Python module `viscon` (docs/python.md). Plain C++ with no
// Python types: each call takes the process-wide library lock (libraryLock()) and may
// therefore run only after the caller has released the GIL.
#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "viscon/scene/scene.h"

namespace viscon::python {

/// The one lock around every call into viscon from Python. viscon's exact geometry is
/// built single-threaded (CGAL_HAS_NO_THREADS: its reference counts and caches are not
/// synchronised), so planning, plan reading, executors and drawing run one at a time.
std::mutex& libraryLock();

/// A scene with the warnings its source produced.
struct SceneValue {
  Scene scene;
  std::vector<std::string> warnings;
};
SceneValue loadScene(const std::string& path);
SceneValue parseSceneText(const std::string& text, const std::string& source);

/// Planner settings of plan(): the command line's `viscon plan` defaults.
struct PlanRequest {
  std::optional<std::vector<std::string>> sensing;
  std::optional<int> max_steps;
  double timeout_s = 60.0;
  int beam = 0;
  int directions = 32;
  int max_level_nodes = 2000;
  double margin_deg = 0.5;
};
/// The plan as viscon-plan/1 JSON and the levels the search explored. Throws InputError
/// for bad options and for scenes that cannot be planned (as `viscon plan`, exit 2).
struct PlanOutput {
  std::string json;
  int levels = 0;
};
PlanOutput planScene(const SceneValue& scene, const PlanRequest& request);

/// Validates viscon-plan/1 text and returns it as planToJson writes it.
std::string normalisePlanJson(const std::string& text, const std::string& source);

struct SimulateRequest {
  long long trials = 0;
  std::uint64_t seed = 1;
  std::string world = "model";
  std::string images = "rendered";
  double inflate = 1.0;
  int threads = 0;
};
/// Monte Carlo results: the viscon-results/1 JSON and one entry per trial (0: success,
/// else the 1-based failed step, with its reason code).
struct SimulateOutput {
  std::string json;
  std::vector<std::int32_t> failed_step;
  std::vector<std::string> reason;
};
SimulateOutput simulatePlan(const SceneValue& scene, const std::string& plan_json,
                            const SimulateRequest& request);

/// A servo task's report: outcome code, message, summary text and viscon-servo/1 JSON.
struct ServoOutput {
  std::string outcome, message, summary, json;
};
/// `task` is a file path (`is_text` false) or YAML text; `world` auto, physics or kinematic.
ServoOutput runServo(const std::string& task, bool is_text, const std::string& world);

/// The scene (and the plan over it, when `plan_json` is not empty) as SVG text or PNG bytes.
std::string renderPicture(const SceneValue& scene, const std::string& plan_json,
                          const std::string& format, bool cspace);

}  // namespace viscon::python
