// The viscon command-line tool.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "demo_fig1.h"
#include "exit_codes.h"
#include "plan_command.h"
#include "render_command.h"
#include "simulate_command.h"
#include "viscon/common/error.h"
#include "viscon/io/scene_reader.h"
#include "viscon/version.h"
#include "viscon/viz/process_caches.h"

int main(int argc, char** argv) {
  using namespace viscon::app;
  CLI::App app{
      "viscon: robot motion planning and execution with visual and physical constraints.\n"
      "Exit status: 0 success, 1 internal error, 2 bad input or usage, 3 no plan, 4 some "
      "simulated trials failed.",
      "viscon"};
  app.set_version_flag("--version", std::string("viscon ") + VISCON_VERSION);
  app.require_subcommand(0, 1);

  std::string demo_out = "out/demo";
  bool quiet = false;
  CLI::App* demo = app.add_subcommand(
      "demo", "Reproduce the paper's Fig. 1: a camera, an edge, its image and points on its "
              "visual constraint surface; printed and written as DIR/fig1.svg.");
  demo->add_option("--out", demo_out, "Output folder (created if missing)")
      ->capture_default_str();
  demo->add_flag("-q,--quiet", quiet, "Print only the summary");

  std::string validate_scene;
  bool strict = false;
  CLI::App* validate = app.add_subcommand(
      "validate", "Read and fully validate a scene file; print a summary and any warnings. "
                  "Exit 0 when valid, 2 when not.");
  validate->add_option("SCENE", validate_scene, "Scene file (YAML, docs/SCENE_FORMAT.md)")
      ->required();
  validate->add_flag("--strict", strict, "Treat warnings (e.g. unknown keys) as errors");

  RenderArgs render_args;
  CLI::App* render = app.add_subcommand(
      "render", "Draw a scene file: workspace, obstacles, camera, field of view, visual "
                "constraint surfaces with their resolution bands, start ball and goal. "
                "Writes SVG and/or PNG (default: SCENE's basename with .svg in the current "
                "folder). Exit 0 when written, 2 on bad input.");
  render->add_option("SCENE", render_args.scene, "Scene file (YAML, docs/SCENE_FORMAT.md)")
      ->required();
  render->add_option("--svg", render_args.svg, "Write the picture as SVG to this file");
  render->add_option("--png", render_args.png, "Write the picture as PNG (144 dpi) to this file");
  render->add_flag("--cspace", render_args.cspace,
                   "Also draw the C-obstacles of the robot shape (configuration space)");

  PlanArgs plan_args;
  CLI::App* plan = app.add_subcommand(
      "plan", "Plan a scene by preimage back-chaining with visual and physical constraints. "
              "Prints the status and a step-by-step summary. Exit 0 when a plan was found, "
              "3 when none exists or none was found, 2 on bad input.");
  plan->add_option("SCENE", plan_args.scene, "Scene file (YAML, docs/SCENE_FORMAT.md)")
      ->required();
  plan->add_option("--sensing", plan_args.sensing,
                   "Comma-separated sensing to use instead of the scene's planner.sensing, "
                   "e.g. force,position (the force-only baseline)");
  plan->add_option("--json", plan_args.json, "Write the plan (viscon-plan/1 JSON) to this file");
  plan->add_option("--svg", plan_args.svg, "Write a picture of the plan as SVG");
  plan->add_option("--png", plan_args.png, "Write a picture of the plan as PNG");
  plan->add_option("--timeout", plan_args.timeout_s, "Planning time budget, seconds")
      ->capture_default_str();
  plan->add_option("--beam", plan_args.beam, "Preimages kept per back-chaining level")
      ->capture_default_str();
  plan->add_option("--directions", plan_args.directions,
                   "Uniformly spaced commanded directions tried per subgoal (critical "
                   "directions of the scene are added)")
      ->capture_default_str();
  plan->add_flag("--vision-force", plan_args.vision_force,
                 "Also report the one-step preimage of the goal with and without goal-driven "
                 "vision + force (paper Fig. 4): areas, contact-edge lengths and ratios");
  plan->add_flag("-q,--quiet", plan_args.quiet, "No progress lines");

  SimulateArgs sim_args;
  CLI::App* simulate = app.add_subcommand(
      "simulate", "Run a plan file against its scene in N seeded Monte Carlo trials with errors "
                  "drawn inside the scene's bounds (times --inflate): start, control cone, "
                  "position, force-normal and image noise. Prints the success rate and every "
                  "failure's step and reason. Exit 0 when every trial succeeded, 4 when some "
                  "failed, 2 on bad input.");
  simulate->add_option("SCENE", sim_args.scene, "Scene file (YAML, docs/SCENE_FORMAT.md)")
      ->required();
  simulate->add_option("--plan", sim_args.plan, "Plan file (viscon-plan/1 JSON from `viscon plan --json`)")
      ->required();
  simulate->add_option("--trials", sim_args.trials, "Number of trials N > 0")->required();
  simulate->add_option("--seed", sim_args.seed, "Seed S; trial i draws its errors from hash(S, i)")
      ->required();
  simulate->add_option("--world", sim_args.world,
                       "model (exact generalized-damper kinematics) or physics (MuJoCo: the "
                       "scene extruded, velocity actuators, contact forces, a rendered camera)")
      ->capture_default_str();
  simulate->add_option("--images", sim_args.images,
                       "Physics world's vision: rendered (MuJoCo offscreen frames read by the "
                       "vision pipeline) or geometric (eq. 1 plus an image error)")
      ->capture_default_str();
  simulate->add_option("--inflate", sim_args.inflate,
                       "Multiply every error bound (start radius, cone, epsilon, delta, "
                       "visual_px) by K, for stress runs")
      ->capture_default_str();
  simulate->add_option("--threads", sim_args.threads, "Worker threads (0: one per core)")
      ->capture_default_str();
  simulate->add_option("--json", sim_args.json, "Write the results (viscon-results/1 JSON)");
  simulate->add_option("--svg", sim_args.svg,
                       "Write the scene with the preimages and up to 100 trajectories "
                       "(successes green, failures red) as SVG");
  simulate->add_flag("-q,--quiet", sim_args.quiet, "No progress bar");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }

  try {
    if (*demo) return runFig1Demo(demo_out, quiet);
    if (*render) {
      // The viscon process owns Cairo: free its font caches when the picture is written.
      struct ReleaseCaches {
        ~ReleaseCaches() { viscon::releaseDrawingCaches(); }
      } release;
      return runRender(render_args);
    }
    if (*plan) {
      struct ReleaseCaches {
        ~ReleaseCaches() { viscon::releaseDrawingCaches(); }
      } release;
      return runPlan(plan_args);
    }
    if (*simulate) {
      struct ReleaseCaches {
        ~ReleaseCaches() { viscon::releaseDrawingCaches(); }
      } release;
      return runSimulate(sim_args);
    }
    if (*validate) {
      const viscon::SceneReadResult r = viscon::readSceneFile(validate_scene);
      for (const std::string& w : r.warnings) std::fprintf(stderr, "viscon: warning: %s\n", w.c_str());
      const viscon::Scene& s = r.scene;
      std::printf("%s: scene '%s' is valid: %zu obstacle(s), %s robot, %s, %zu feature(s), "
                  "goal %s, sensing",
                  validate_scene.c_str(), s.name.c_str(), s.obstacles.size(),
                  s.robot.isPoint() ? "point" : "polygonal", s.camera ? "camera" : "no camera",
                  s.features.size(),
                  s.goal.kind == viscon::SceneGoal::Kind::kEdge ? "edge" : "region");
      for (viscon::Sensing m : s.planner.sensing)
        std::printf(" %s", std::string(viscon::toString(m)).c_str());
      std::printf("\n");
      if (strict && !r.warnings.empty()) {
        std::fprintf(stderr, "viscon: error: %zu warning(s) with --strict\n", r.warnings.size());
        return kExitBadInput;
      }
      return kExitOk;
    }
    std::fputs(app.help().c_str(), stdout);
    return kExitOk;
  } catch (const viscon::InputError& e) {
    std::fprintf(stderr, "viscon: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "viscon: internal error: %s\n", e.what());
    return kExitInternal;
  }
}
