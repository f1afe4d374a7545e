#include "plan_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>

#include "exit_codes.h"
#include "interrupt.h"
#include "plan_text.h"
#include "scene_checks.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/common/output_files.h"
#include "viscon/io/plan_json.h"
#include "viscon/io/scene_reader.h"
#include "viscon/planning/planner.h"
#include "viscon/planning/vision_force_preimage.h"
#include "viscon/viz/plan_picture.h"
#include "viscon/viz/scene_drawing.h"

namespace viscon::app {

namespace {

std::vector<Sensing> parseSensingList(const std::string& text) {
  std::vector<Sensing> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto s = parseSensing(item);
    if (!s)
      throw InputError("--sensing: unknown sensing '" + item +
                       "'; expected a comma-separated list of force, position, vision");
    out.push_back(*s);
  }
  if (out.empty()) throw InputError("--sensing: expected at least one of force, position, vision");
  return out;
}

// The planner's options from the command line; InputError naming the flag when one is out
// of range.
PlannerOptions plannerOptions(const PlanArgs& args) {
  PlannerOptions options;
  if (!args.sensing.empty()) options.sensing = parseSensingList(args.sensing);
  options.timeout_s = args.timeout_s;
  options.beam = args.beam;
  options.max_level_nodes = args.max_level_nodes;
  options.uniform_directions = args.directions;
  options.robust_margin_deg = args.margin_deg;
  if (const std::string why = options.invalidReason(); !why.empty()) {
    // Name the command-line option, not the library's.
    static const std::pair<const char*, const char*> kNames[] = {
        {"uniform_directions", "--directions"}, {"beam", "--beam"},
        {"max_level_nodes", "--max-level-nodes"}, {"timeout_s", "--timeout"},
        {"robust_margin_deg", "--margin"}, {"sensing", "--sensing"}};
    std::string text = why;
    for (const auto& [lib, cli] : kNames)
      if (text.rfind(lib, 0) == 0) text = cli + text.substr(std::string(lib).size());
    throw InputError(text);
  }
  return options;
}

void printPlan(const Scene& scene, const Plan& plan) {
  const std::string sensing = sensingList(plan.sensing);
  std::printf("%s: %s with sensing [%s] in %.1f ms (%zu backprojections, %d level(s))\n",
              scene.name.c_str(), std::string(toString(plan.status)).c_str(), sensing.c_str(),
              plan.planning_ms, plan.backprojections, plan.levels);
  if (plan.status == PlanStatus::kFound) {
    std::printf("%zu step(s):\n", plan.steps.size());
    for (std::size_t i = 0; i < plan.steps.size(); ++i)
      std::printf("  %zu. %s\n", i + 1, describeStep(plan.steps[i]).c_str());
  } else {
    std::printf("no plan: %s\n", plan.message.c_str());
  }
}

// Paper Fig. 4: the one-step preimage of the goal with and without vision + force.
void printVisionForce(const PlanningProblem& problem, const PlannerOptions& options) {
  const VisionForcePreimage vf = visionForcePreimage(problem, options);
  const double a0 = vf.area_without.area(), a1 = vf.area_with.area();
  std::printf("one-step preimage of the goal, commanded v* = %s:\n", format(vf.velocity).c_str());
  std::printf("  without vision + force: area %.4g m^2, contact edges %.4g m\n", a0, vf.length_without);
  std::printf("  with vision + force:    area %.4g m^2, contact edges %.4g m\n", a1, vf.length_with);
  std::printf("  ratio (with / without): area %.3g, contact edges %.3g\n", a0 > 0 ? a1 / a0 : 0.0,
              vf.length_without > 0 ? vf.length_with / vf.length_without : 0.0);
}

void writeOutputs(const PlanArgs& args, const Scene& scene, const Plan& plan,
                  OutputFiles& outputs) {
  if (!args.json.empty()) outputs.write(args.json, planToJson(plan) + "\n");
  if (!args.svg.empty() || !args.png.empty()) {
    Canvas canvas = renderScene(scene);
    drawPlan(canvas, scene, plan);
    if (!args.svg.empty()) outputs.write(args.svg, canvas.svg());
    if (!args.png.empty()) outputs.write(args.png, canvas.png());
  }
  outputs.commit();
  for (const std::string* f : {&args.json, &args.svg, &args.png})
    if (!f->empty()) std::printf("wrote %s\n", f->c_str());
}

}  // namespace

int runPlan(const PlanArgs& args) {
  const auto start = std::chrono::steady_clock::now();  // --timeout counts from here
  OutputFiles outputs;  // checked now, written all or nothing at the end
  if (!args.json.empty()) outputs.add(args.json, "--json");
  if (!args.svg.empty()) outputs.add(args.svg, "--svg");
  if (!args.png.empty()) outputs.add(args.png, "--png");
  outputs.refuseInput(args.scene, "the scene");
  // Reading the scene and building its configuration space have no stopping point of
  // their own: past the budget, the process ends with the timeout status.
  auto budget = std::make_optional<Deadline>(
      start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(args.timeout_s)),
      kExitNoPlan, "timeout: the planning time budget ran out");
  setActivity("reading " + args.scene);
  const SceneReadResult read = readSceneFile(args.scene);
  for (const std::string& w : read.warnings) std::fprintf(stderr, "viscon: warning: %s\n", w.c_str());
  const Scene& scene = read.scene;
  PlannerOptions options = plannerOptions(args);
  // Planning has no stopping point of its own: a signal ends it at once, saying how far
  // it got (interrupt.h).
  setActivity("building the configuration space of " + scene.name);
  options.progress = [&, quiet = args.quiet](int level, std::size_t nodes, std::size_t bps) {
    setActivity("planning " + scene.name + " (" + std::to_string(level) + " level(s) done, " +
                std::to_string(bps) + " backprojection(s) so far)");
    if (!quiet)
      std::fprintf(stderr, "  level %d: %zu preimage(s), %zu backprojection(s) so far\n", level,
                   nodes, bps);
  };
  const PlanningProblem problem =
      checkedProblem(scene, args.scene, options.sensing.value_or(scene.planner.sensing));
  budget.reset();  // the planner keeps to the rest of the budget itself
  setActivity("planning " + scene.name + " (the first level)");
  // The budget covers reading the scene and building the configuration space as well.
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  options.timeout_s = std::max(1e-3, options.timeout_s - spent);
  const Plan plan = viscon::plan(problem, scene.name, options);
  setActivity("reporting the plan of " + scene.name);
  printPlan(scene, plan);
  if (args.vision_force) printVisionForce(problem, options);
  // An invalid start or goal is bad input (exit 2, no output written, as for any other
  // bad input); every other status is a result, written with its reason.
  if (plan.status == PlanStatus::kInvalidStart || plan.status == PlanStatus::kInvalidGoal) {
    std::fprintf(stderr, "viscon: error: %s: %s\n", args.scene.c_str(), plan.message.c_str());
    return kExitBadInput;
  }
  writeOutputs(args, scene, plan, outputs);
  return plan.status == PlanStatus::kFound ? kExitOk : kExitNoPlan;
}

}  // namespace viscon::app
