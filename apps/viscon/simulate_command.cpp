#include "simulate_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "exit_codes.h"
#include "interrupt.h"
#include "progress.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/common/output_files.h"
#include "viscon/io/plan_reader.h"
#include "viscon/io/scene_reader.h"
#include "viscon/physics/physics_executor.h"
#include "viscon/servo/puma_execution.h"
#include "viscon/sim/monte_carlo.h"
#include "viscon/sim/results_json.h"
#include "viscon/viz/plan_drawing.h"
#include "viscon/viz/scene_drawing.h"

namespace viscon::app {

namespace {

std::string picture(const Scene& scene, const Plan& plan, const MonteCarloResults& results) {
  Canvas canvas = renderScene(scene);
  std::vector<PreimageDrawing> pre;
  for (std::size_t i = 0; i < plan.steps.size(); ++i)
    if (plan.steps[i].action == PlanStep::Action::kMove && !plan.steps[i].preimage.empty())
      pre.push_back(
          PreimageDrawing{static_cast<int>(i + 1), plan.steps[i].preimage.polygons(), ""});
  drawPreimages(canvas, pre);
  std::vector<TrajectoryDrawing> paths;
  for (const TrialPath& p : results.paths) paths.push_back({p.points, p.success});
  drawTrajectories(canvas, paths);
  return canvas.svg();
}

// The options CLI11 cannot check by type alone.
void checkArgs(const SimulateArgs& args) {
  if (args.world != "model" && args.world != "physics" && args.world != "puma")
    throw InputError("--world: unknown world '" + args.world +
                     "'; expected model, physics or puma");
  if (args.images != "rendered" && args.images != "geometric")
    throw InputError("--images: unknown image model '" + args.images +
                     "'; expected rendered or geometric");
  if (args.world != "model" && args.trials > SimulateArgs::kMaxPhysicsTrials)
    throw InputError("--trials: got " + std::to_string(args.trials) +
                     "; expected at most 1000000 in the " + args.world + " world");
  if (!(args.inflate > 0.0 && std::isfinite(args.inflate)))
    throw InputError("--inflate: expected a finite factor > 0, got " +
                     std::to_string(args.inflate));
  if (args.camera_rate != 0.0) {
    if (args.world == "model")
      throw InputError("--camera-rate: the model world has no camera frames; expected "
                       "--world physics or puma");
    if (!(args.camera_rate >= 1.0 && args.camera_rate <= 1000.0))
      throw InputError("--camera-rate: expected frames per second in [1, 1000], got " +
                       format(args.camera_rate));
  }
}

// The scene with the PUMA's camera rate from --camera-rate, when given.
Scene withCameraRate(const Scene& scene, double rate) {
  Scene s = scene;
  if (rate > 0.0) {
    ScenePuma puma = s.puma.value_or(ScenePuma{});
    puma.camera_rate = rate;
    s.puma = puma;
  }
  return s;
}

// The PUMA world: the arm's check of the plan before any trial, then the trials.
MonteCarloResults runPuma(const SimulateArgs& args, const Scene& scene, const Plan& plan,
                          const Executor& executor, MonteCarloOptions& mo,
                          const std::string& frames_dir) {
  const std::string what = args.plan + " against " + args.scene + " (PUMA world): ";
  if (!frames_dir.empty() && !scene.camera)
    throw InputError("--frames " + args.frames + ": the scene has no camera to render");
  try {
    const PumaPlaneOptions puma = pumaOptionsFor(scene, plan);
    const physics::PhysicsExecutor px(
        scene, plan, pumaExecutorOptions(scene, puma, args.inflate, args.images == "rendered"));
    setActivity("checking the plan on the PUMA");
    PumaPlaneWorld world(scene, puma);
    checkPlanOnArm(world, scene, plan, executor.startRadius());
    setActivity("simulating " + scene.name + " on the PUMA");
    mo.keep_paths = std::min<std::size_t>(mo.trials, 100);
    mo.keep_traces = true;
    return runPumaMonteCarlo(px, mo, puma,
                             frames_dir.empty() ? physics::StepEndHook{} : pumaFrameWriter(frames_dir));
  } catch (const InputError& e) {
    throw InputError(what + e.what());
  }
}

MonteCarloResults run(const SimulateArgs& args, const Scene& scene, const Plan& plan,
                      MonteCarloOptions& mo, const std::string& frames_dir) {
  ExecutorOptions eo;
  eo.inflate = args.inflate;
  const auto against = [&](const char* world, const auto& make) {
    try {
      return make();
    } catch (const InputError& e) {
      throw InputError(args.plan + " against " + args.scene + world + ": " + e.what());
    }
  };
  const Executor executor = against("", [&] { return Executor(scene, plan, eo); });
  const StopAtChecks checks;  // a signal ends the trials at the next chunk
  mo.stop = interruptRequested;
  if (args.world == "model") return runMonteCarlo(executor, mo);
  if (args.world == "puma")
    return runPuma(args, withCameraRate(scene, args.camera_rate), plan, executor, mo, frames_dir);
  physics::PhysicsOptions po;
  po.inflate = args.inflate;
  po.rendered = args.images == "rendered";
  if (args.camera_rate > 0.0) po.camera_rate = args.camera_rate;
  const physics::PhysicsExecutor physics_executor =
      against(" (physics world)", [&] { return physics::PhysicsExecutor(scene, plan, po); });
  mo.keep_paths = std::min<std::size_t>(mo.trials, 100);
  return physics::runPhysicsMonteCarlo(physics_executor, mo);
}

void printSummary(const SimulateArgs& args, const Scene& scene, const MonteCarloResults& results) {
  std::printf("%s: %s\n", scene.name.c_str(), results.briefReport().c_str());
  if (args.threads > results.threads)
    std::fprintf(stderr, "viscon: note: --threads %d: ran on %d thread(s), the most this machine "
                 "allows\n", args.threads, results.threads);
  if (results.failures.empty()) return;
  std::printf("failures by step and reason:\n");
  for (const std::string& line : results.failureSummary()) std::printf("  %s\n", line.c_str());
  const std::size_t shown = std::min<std::size_t>(results.failures.size(), 5);
  std::printf("first %zu failure(s):\n", shown);
  for (std::size_t i = 0; i < shown; ++i)
    std::printf("  trial %zu: %s\n", results.failures[i].trial,
                results.failures[i].detail.c_str());
}

}  // namespace

int runSimulate(const SimulateArgs& args) {
  checkArgs(args);
  OutputFiles outputs;  // checked now, written all or nothing at the end
  if (!args.json.empty()) outputs.add(args.json, "--json");
  if (!args.svg.empty()) outputs.add(args.svg, "--svg");
  if (!args.frames.empty() && args.world != "puma")
    throw InputError("--frames: frames are rendered in the PUMA world only; add --world puma");
  if (!args.frames.empty()) outputs.addFolder(args.frames, "--frames");
  outputs.refuseInput(args.scene, "the scene");
  outputs.refuseInput(args.plan, "the plan");
  setActivity("reading " + args.scene + " and " + args.plan);
  const SceneReadResult read = readSceneFile(args.scene);
  for (const std::string& w : read.warnings)
    std::fprintf(stderr, "viscon: warning: %s\n", w.c_str());
  const Scene& scene = read.scene;
  const Plan plan = readPlanFile(args.plan);

  MonteCarloOptions mo;
  mo.trials = static_cast<std::size_t>(args.trials);
  mo.seed = args.seed;
  mo.threads = args.threads;
  mo.progress = CountProgress("trials", args.quiet);
  setActivity("simulating " + scene.name);
  const MonteCarloResults results =
      run(args, scene, plan, mo, args.frames.empty() ? "" : outputs.temporary(args.frames));
  if (results.interrupted || interruptRequested()) {
    std::fprintf(stderr,
                 "viscon: interrupted after %zu of %lld trials (%zu successes, %zu failures); "
                 "no output written\n",
                 results.trials, args.trials, results.successes, results.failures.size());
    return kExitInterrupted;
  }
  printSummary(args, scene, results);
  setActivity("writing the outputs");
  if (!args.json.empty()) outputs.write(args.json, resultsToJson(results) + "\n");
  if (!args.svg.empty()) outputs.write(args.svg, picture(scene, plan, results));
  outputs.commit();
  if (!args.json.empty()) std::printf("wrote %s\n", args.json.c_str());
  if (!args.svg.empty())
    std::printf("wrote %s (%zu trajectories)\n", args.svg.c_str(), results.paths.size());
  if (!args.frames.empty())
    std::printf("wrote %s (the start and step ends of %zu trials)\n", args.frames.c_str(),
                results.paths.size());
  return results.failures.empty() ? kExitOk : kExitTrialsFailed;
}

}  // namespace viscon::app
