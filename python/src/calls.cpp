#include "calls.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "scene_checks.h"
#include "viscon/common/error.h"
#include "viscon/io/plan_json.h"
#include "viscon/io/plan_reader.h"
#include "viscon/io/scene_reader.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/physics/physics_executor.h"
#include "viscon/planning/planner.h"
#include "viscon/servo/servo_task.h"
#include "viscon/sim/monte_carlo.h"
#include "viscon/sim/results_json.h"
#include "viscon/viz/plan_picture.h"
#include "viscon/viz/scene_drawing.h"

namespace viscon::python {

std::mutex& libraryLock() {
  static std::mutex m;
  return m;
}

namespace {

using Lock = std::lock_guard<std::mutex>;

SceneValue fromRead(SceneReadResult read) {
  return SceneValue{std::move(read.scene), std::move(read.warnings)};
}

// The planner options of a request, with the Python keyword in messages.
PlannerOptions plannerOptions(const PlanRequest& r) {
  PlannerOptions o;
  if (r.sensing) {
    std::vector<Sensing> list;
    for (const std::string& name : *r.sensing) {
      const auto s = parseSensing(name);
      if (!s)
        throw InputError("sensing: unknown sensing '" + name +
                         "'; expected a list of force, position, vision");
      list.push_back(*s);
    }
    if (list.empty()) throw InputError("sensing: expected at least one of force, position, vision");
    o.sensing = list;
  }
  if (r.max_steps && (*r.max_steps < 1 || *r.max_steps > PlannerOptions::kMaxSteps))
    throw InputError("max_steps: got " + std::to_string(*r.max_steps) +
                     "; expected an integer in [1, " + std::to_string(PlannerOptions::kMaxSteps) +
                     "]");
  o.max_steps = r.max_steps;
  o.timeout_s = r.timeout_s;
  o.beam = r.beam;
  o.max_level_nodes = r.max_level_nodes;
  o.uniform_directions = r.directions;
  o.robust_margin_deg = r.margin_deg;
  if (const std::string why = o.invalidReason(); !why.empty()) {
    static const std::pair<const char*, const char*> kNames[] = {
        {"uniform_directions", "directions"},
        {"timeout_s", "timeout"},
        {"robust_margin_deg", "margin"}};
    std::string text = why;
    for (const auto& [lib, py] : kNames)
      if (text.rfind(lib, 0) == 0) text = py + text.substr(std::string(lib).size());
    throw InputError(text);
  }
  return o;
}

void checkSimulate(const SimulateRequest& r) {
  if (r.world != "model" && r.world != "physics")
    throw InputError("world: unknown world '" + r.world + "'; expected model or physics");
  if (r.images != "rendered" && r.images != "geometric")
    throw InputError("images: unknown image model '" + r.images +
                     "'; expected rendered or geometric");
  const long long most = r.world == "physics" ? 1000000 : 100000000;
  if (r.trials < 1 || r.trials > most)
    throw InputError("trials: got " + std::to_string(r.trials) + "; expected an integer in [1, " +
                     std::to_string(most) + "] in the " + r.world + " world");
  if (!(r.inflate > 0.0 && std::isfinite(r.inflate)))
    throw InputError("inflate: expected a finite factor > 0, got " + std::to_string(r.inflate));
  if (r.threads < 0 || r.threads > 1024)
    throw InputError("threads: got " + std::to_string(r.threads) +
                     "; expected an integer in [0, 1024]");
}

MonteCarloResults runTrials(const Scene& scene, const Plan& plan, const SimulateRequest& r,
                            MonteCarloOptions& mo) {
  const auto against = [&](const char* world, const auto& make) {
    try {
      return make();
    } catch (const InputError& e) {
      throw InputError("the plan against " + scene.source + world + ": " + e.what());
    }
  };
  ExecutorOptions eo;
  eo.inflate = r.inflate;
  const Executor executor = against("", [&] { return Executor(scene, plan, eo); });
  if (r.world != "physics") return runMonteCarlo(executor, mo);
  physics::PhysicsOptions po;
  po.inflate = r.inflate;
  po.rendered = r.images == "rendered";
  const physics::PhysicsExecutor physics_executor =
      against(" (physics world)", [&] { return physics::PhysicsExecutor(scene, plan, po); });
  return physics::runPhysicsMonteCarlo(physics_executor, mo);
}

ServoWorld servoWorld(const std::string& name) {
  std::string why;
  if (name == "kinematic") return ServoWorld::kKinematic;
  if (name == "physics") {
    if (!physics::offscreenAvailable(&why))
      throw InputError("world physics: offscreen rendering is unavailable: " + why);
    return ServoWorld::kPhysics;
  }
  if (name != "auto")
    throw InputError("world: unknown world '" + name + "'; expected auto, physics or kinematic");
  return physics::offscreenAvailable(&why) ? ServoWorld::kPhysics : ServoWorld::kKinematic;
}

}  // namespace

SceneValue loadScene(const std::string& path) {
  const Lock lock(libraryLock());
  return fromRead(readSceneFile(path));
}

SceneValue parseSceneText(const std::string& text, const std::string& source) {
  const Lock lock(libraryLock());
  return fromRead(parseScene(text, source));
}

PlanOutput planScene(const SceneValue& value, const PlanRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  const Lock lock(libraryLock());
  PlannerOptions options = plannerOptions(request);
  const Scene& scene = value.scene;
  const PlanningProblem problem =
      app::checkedProblem(scene, scene.source, options.sensing.value_or(scene.planner.sensing));
  // The budget covers building the problem, as in `viscon plan`.
  const double spent =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  options.timeout_s = std::max(1e-3, options.timeout_s - spent);
  const Plan plan = viscon::plan(problem, scene.name, options);
  if (plan.status == PlanStatus::kInvalidStart || plan.status == PlanStatus::kInvalidGoal)
    throw InputError(scene.source + ": " + plan.message);
  return PlanOutput{planToJson(plan), plan.levels};
}

std::string normalisePlanJson(const std::string& text, const std::string& source) {
  const Lock lock(libraryLock());
  return planToJson(parsePlanJson(text, source));
}

SimulateOutput simulatePlan(const SceneValue& value, const std::string& plan_json,
                            const SimulateRequest& request) {
  checkSimulate(request);
  const Lock lock(libraryLock());
  const Plan plan = parsePlanJson(plan_json, "the plan");
  MonteCarloOptions mo;
  mo.trials = static_cast<std::size_t>(request.trials);
  mo.seed = request.seed;
  mo.threads = request.threads;
  mo.keep_paths = 0;
  const MonteCarloResults results = runTrials(value.scene, plan, request, mo);
  SimulateOutput out;
  out.json = resultsToJson(results);
  out.failed_step.assign(results.trials, 0);
  out.reason.assign(results.trials, "success");
  for (const TrialFailure& f : results.failures) {
    out.failed_step[f.trial] = f.step;
    out.reason[f.trial] = std::string(toString(f.reason));
  }
  return out;
}

ServoOutput runServo(const std::string& task, bool is_text, const std::string& world) {
  const Lock lock(libraryLock());
  ServoRunOptions options;
  options.world = servoWorld(world);
  const ServoTask parsed = is_text ? parseServoTask(task, "the task") : readServoTask(task);
  const ServoReport report = runServoTask(parsed, options);
  return ServoOutput{std::string(toString(report.outcome)), report.message, report.summary(),
                     report.json()};
}

std::string renderPicture(const SceneValue& value, const std::string& plan_json,
                          const std::string& format, bool cspace) {
  if (format != "svg" && format != "png")
    throw InputError("format: unknown picture format '" + format + "'; expected svg or png");
  const Lock lock(libraryLock());
  SceneDrawOptions options;
  options.cspace = cspace;
  Canvas canvas = renderScene(value.scene, options);
  if (!plan_json.empty()) {
    const Plan plan = parsePlanJson(plan_json, "the plan");
    if (plan.scene != value.scene.name)
      throw InputError("the plan is for scene '" + plan.scene + "', not for scene '" +
                       value.scene.name + "' of " + value.scene.source);
    drawPlan(canvas, value.scene, plan);
  }
  return format == "svg" ? canvas.svg() : canvas.png();
}

}  // namespace viscon::python
