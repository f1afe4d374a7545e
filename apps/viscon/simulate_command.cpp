#include "simulate_command.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "exit_codes.h"
#include "viscon/common/error.h"
#include "viscon/io/plan_reader.h"
#include "viscon/io/scene_reader.h"
#include "viscon/physics/physics_executor.h"
#include "viscon/sim/monte_carlo.h"
#include "viscon/sim/results_json.h"
#include "viscon/viz/plan_drawing.h"
#include "viscon/viz/scene_drawing.h"

namespace viscon::app {

namespace {

// A one-line bar on stderr, redrawn in place.
void drawProgress(std::size_t done, std::size_t total) {
  constexpr int kWidth = 40;
  const double f = total ? double(done) / double(total) : 1.0;
  const int filled = static_cast<int>(f * kWidth);
  std::fprintf(stderr, "\r  [%.*s%*s] %3d%% %zu/%zu trials", filled,
               "########################################", kWidth - filled, "",
               static_cast<int>(100.0 * f), done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

void writePicture(const Scene& scene, const Plan& plan, const MonteCarloResults& results,
                  const std::string& path) {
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
  canvas.writeSvg(path);
}

}  // namespace

int runSimulate(const SimulateArgs& args) {
  if (args.trials <= 0)
    throw InputError("--trials: expected a positive number of trials, got " +
                     std::to_string(args.trials));
  if (args.world != "model" && args.world != "physics")
    throw InputError("--world: unknown world '" + args.world + "'; expected model or physics");
  if (args.images != "rendered" && args.images != "geometric")
    throw InputError("--images: unknown image model '" + args.images +
                     "'; expected rendered or geometric");
  if (args.threads < 0) throw InputError("--threads: expected >= 0 (0: one per core)");
  const SceneReadResult read = readSceneFile(args.scene);
  for (const std::string& w : read.warnings)
    std::fprintf(stderr, "viscon: warning: %s\n", w.c_str());
  const Scene& scene = read.scene;
  const Plan plan = readPlanFile(args.plan);
  ExecutorOptions eo;
  eo.inflate = args.inflate;
  if (!(eo.inflate > 0.0 && std::isfinite(eo.inflate)))
    throw InputError("--inflate: expected a finite factor > 0, got " +
                     std::to_string(args.inflate));
  const Executor executor = [&] {
    try {
      return Executor(scene, plan, eo);
    } catch (const InputError& e) {
      throw InputError(args.plan + " against " + args.scene + ": " + e.what());
    }
  }();

  MonteCarloOptions mo;
  mo.trials = static_cast<std::size_t>(args.trials);
  mo.seed = args.seed;
  mo.threads = args.threads;
  if (!args.quiet && isatty(fileno(stderr))) mo.progress = drawProgress;
  MonteCarloResults results;
  if (args.world == "physics") {
    physics::PhysicsOptions po;
    po.inflate = args.inflate;
    po.rendered = args.images == "rendered";
    const physics::PhysicsExecutor physics_executor = [&] {
      try {
        return physics::PhysicsExecutor(scene, plan, po);
      } catch (const InputError& e) {
        throw InputError(args.plan + " against " + args.scene + " (physics world): " + e.what());
      }
    }();
    mo.keep_paths = std::min<std::size_t>(mo.trials, 100);
    results = physics::runPhysicsMonteCarlo(physics_executor, mo);
  } else {
    results = runMonteCarlo(executor, mo);
  }

  std::printf("%s: %s\n", scene.name.c_str(), results.briefReport().c_str());
  if (!results.failures.empty()) {
    std::printf("failures by step and reason:\n");
    for (const std::string& line : results.failureSummary()) std::printf("  %s\n", line.c_str());
    const std::size_t shown = std::min<std::size_t>(results.failures.size(), 5);
    std::printf("first %zu failure(s):\n", shown);
    for (std::size_t i = 0; i < shown; ++i)
      std::printf("  trial %zu: %s\n", results.failures[i].trial,
                  results.failures[i].detail.c_str());
  }
  if (!args.json.empty()) {
    writeResultsFile(results, args.json);
    std::printf("wrote %s\n", args.json.c_str());
  }
  if (!args.svg.empty()) {
    writePicture(scene, plan, results, args.svg);
    std::printf("wrote %s (%zu trajectories)\n", args.svg.c_str(), results.paths.size());
  }
  return results.failures.empty() ? kExitOk : kExitTrialsFailed;
}

}  // namespace viscon::app
