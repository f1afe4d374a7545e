// The viscon command-line tool.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <limits>
#include <exception>
#include <string>

#include "demo_command.h"
#include "exit_codes.h"
#include "integer_option.h"
#include "interrupt.h"
#include "plan_command.h"
#include "render_command.h"
#include "servo_command.h"
#include "simulate_command.h"
#include "sweep_command.h"
#include "validate_command.h"
#include "viscon/common/error.h"
#include "viscon/io/scene_reader.h"
#include "viscon/planning/planner.h"
#include "viscon/version.h"
#include "viscon/viz/process_caches.h"

namespace {
// --seed: any 64-bit unsigned value.
constexpr std::uint64_t kMaxSeed = std::numeric_limits<std::uint64_t>::max();
}  // namespace

int main(int argc, char** argv) {
  using namespace viscon::app;
  watchInterrupts();  // first, before any thread starts
  CLI::App app{
      "viscon: robot motion planning and execution with visual and physical constraints.\n"
      "Exit status: 0 success, 1 internal error, 2 bad input or usage, 3 no plan, 4 some "
      "simulated trials failed, 5 a servo task did not succeed.",
      "viscon"};
  app.set_version_flag("--version", std::string("viscon ") + VISCON_VERSION);
  app.require_subcommand(0, 1);

  DemoArgs demo_args;
  CLI::App* demo = app.add_subcommand(
      "demo", "The paper's experiments end to end: Figs. 1-4 from real computation, fig3 and "
              "fig4 planned with vision + force and force only, every found plan simulated, "
              "the servo examples; writes DIR/report.html (self-contained), the PNG and SVG "
              "figures and the plan and results files, and prints a summary table. Exit 0, "
              "4 when some trial of a found plan failed.");
  demo->add_option("--out", demo_args.out, "Output folder (created if missing)")
      ->capture_default_str();
  demo->add_option("--examples", demo_args.examples,
                   "Folder with fig3.yaml and fig4.yaml (default: ./examples, else the source "
                   "tree's)");
  addIntegerOption(demo, "--trials", demo_args.trials, 1, SimulateArgs::kMaxTrials,
                   "Model-world Monte Carlo trials per plan");
  addIntegerOption(demo, "--physics-trials", demo_args.physics_trials, 0,
                   SimulateArgs::kMaxPhysicsTrials,
                   "Physics-world trials per plan, when the physics world is available (0: "
                   "none)");
  addIntegerOption(demo, "--puma-trials", demo_args.puma_trials, 0, 100,
                   "Trials of fig3's vision + force plan executed by the PUMA 560 in its work "
                   "cell (0: none)");
  addIntegerOption(demo, "--seed", demo_args.seed, 0, kMaxSeed, "Seed of the trials");
  demo->add_flag("-q,--quiet", demo_args.quiet, "No progress on stderr; only the summary");

  ValidateArgs validate_args;
  CLI::App* validate = app.add_subcommand(
      "validate", "Read and fully validate a scene file; print a summary and any warnings. "
                  "Exit 0 when valid, 2 when not.");
  validate->add_option("SCENE", validate_args.scene, "Scene file (YAML, docs/SCENE_FORMAT.md)")
      ->required();
  validate->add_flag("--strict", validate_args.strict,
                     "Treat warnings (e.g. unknown keys) as errors");

  RenderArgs render_args;
  CLI::App* render = app.add_subcommand(
      "render", "Draw a scene file: workspace, obstacles, camera, field of view, visual "
                "constraint surfaces with their resolution bands, start ball and goal. "
                "Writes SVG and/or PNG (default: SCENE's basename with .svg in the current "
                "folder). Exit 0 when written, 2 on bad input.");
  render->add_option("SCENE", render_args.scene, "Scene file (YAML, docs/SCENE_FORMAT.md)")
      ->required();
  render->add_option("--plan", render_args.plan,
                     "Draw this plan (viscon-plan/1 JSON) over the scene: each step's preimage "
                     "shaded, its commanded cone and its expected set");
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
  addIntegerOption(plan, "--beam", plan_args.beam, 0, viscon::PlannerOptions::kMaxLevelNodes,
                   "Preimages kept per back-chaining level, largest first (a beam search; the "
                   "status is then 'pruned' when it cut anything); 0: exhaustive");
  addIntegerOption(plan, "--max-level-nodes", plan_args.max_level_nodes, 1,
                   viscon::PlannerOptions::kMaxLevelNodes,
                   "Work cap: preimages kept per level at most (exhaustive search)");
  addIntegerOption(plan, "--directions", plan_args.directions, 4,
                   viscon::PlannerOptions::kMaxDirections,
                   "Uniformly spaced commanded directions tried per subgoal (critical "
                   "directions of the scene are added)");
  plan->add_option("--margin", plan_args.margin_deg,
                   "Robust margin, degrees: plan for the control cone widened by this much, so "
                   "that no step relies on a crawl along an edge met almost head-on "
                   "(docs/planning.md); 0 plans for the scene's cone exactly")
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
  addIntegerOption(simulate, "--trials", sim_args.trials, 1, SimulateArgs::kMaxTrials,
                   "Number of trials N (at most 1000000 in the physics world)")
      ->default_str("")
      ->required();
  addIntegerOption(simulate, "--seed", sim_args.seed, 0, kMaxSeed,
                   "Seed S; trial i draws its errors from hash(S, i)")
      ->default_str("")
      ->required();
  simulate->add_option("--world", sim_args.world,
                       "model (exact generalized-damper kinematics), physics (MuJoCo: the "
                       "scene extruded, velocity actuators, contact forces, a rendered camera) "
                       "or puma (the scene in a plane of the PUMA 560 work cell: the arm "
                       "carries P-hat, 640x480 camera, wrist force sensor, wrong model)")
      ->capture_default_str();
  simulate->add_option("--images", sim_args.images,
                       "Physics world's vision: rendered (MuJoCo offscreen frames read by the "
                       "vision pipeline) or geometric (eq. 1 plus an image error)")
      ->capture_default_str();
  simulate->add_option("--inflate", sim_args.inflate,
                       "Multiply every error bound (start radius, cone, epsilon, delta, "
                       "visual_px) by K, for stress runs")
      ->capture_default_str();
  addIntegerOption(simulate, "--threads", sim_args.threads, 0, SimulateArgs::kMaxThreads,
                   "Worker threads (0: one per core; more than the cores run as many as the "
                   "cores)");
  simulate->add_option("--json", sim_args.json, "Write the results (viscon-results/1 JSON)");
  simulate->add_option("--svg", sim_args.svg,
                       "Write the scene with the preimages and up to 100 trajectories "
                       "(successes green, failures red) as SVG");
  simulate->add_option("--frames", sim_args.frames,
                       "--world puma: write the camera's view at each kept trial's start and "
                       "at every step's end as PNG files in this folder (created; the first "
                       "100 trials), with the extracted marker, the true P-hat's image and "
                       "the features' images drawn on them");
  simulate->add_option("--camera-rate", sim_args.camera_rate,
                       "Physics and PUMA worlds: the camera's frames per second, 1 to 1000 "
                       "(default: 100 in the physics world, the scene's puma.camera_rate, "
                       "default 30, on the PUMA)");
  simulate->add_flag("-q,--quiet", sim_args.quiet, "No progress on stderr");

  ServoArgs servo_args;
  CLI::App* servo = app.add_subcommand(
      "servo", "Run a PUMA 560 visual servo task (Type I, Type II, visual guarded stop or vision "
               "+ force; docs/SERVO_TASKS.md) with a wrong kinematic and camera model, in MuJoCo "
               "with rendered frames and OpenCV feature extraction or in the kinematic world. "
               "Prints the image tracking error (max, RMS, final, px), the drift without visual "
               "correction, the DLS damping, frames and time. Exit 0 when the task succeeded, 5 "
               "when it did not, 2 on bad input.");
  servo->add_option("TASK", servo_args.task, "Task file (YAML, docs/SERVO_TASKS.md)")->required();
  servo->add_option("--json", servo_args.json, "Write the report (viscon-servo/1 JSON) to this file");
  servo->add_option("--frames", servo_args.frames,
                    "Write rendered PNG frames of the first run, with the extracted marker and "
                    "edges drawn on them, into this folder (physics world)");
  addIntegerOption(servo, "--frame-every", servo_args.frame_every, 1, 1000000,
                   "Write every n-th rendered frame");
  servo->add_option("--world", servo_args.world,
                    "auto (physics when offscreen rendering is available, else kinematic), "
                    "physics (MuJoCo + rendered camera + OpenCV) or kinematic")
      ->capture_default_str();
  servo->add_flag("-q,--quiet", servo_args.quiet, "Print only the outcome line");

  SweepArgs sweep_args;
  SweepMergeArgs merge_args;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Run a parameter sweep (docs/SWEEP_FORMAT.md): every case (scene x grid of "
               "overrides x sensing) planned, and found plans simulated in seeded model-world "
               "trials; one shard of the cases per run, written to DIR/shard-I-of-N.jsonl after "
               "each case, so that a run that stops resumes where it was. Exit 0 when the "
               "shard is done, 2 on bad input, 130 when interrupted (finished cases kept).");
  sweep->add_option("SPEC", sweep_args.spec, "Sweep file (YAML)");
  sweep->add_option("--shard", sweep_args.shard,
                    "i/N: run the cases c with c mod N = i (0 <= i < N <= 100000)")
      ->capture_default_str();
  sweep->add_option("--out", sweep_args.out, "Folder of the shard files (created if missing)");
  addIntegerOption(sweep, "--threads", sweep_args.threads, 0, SimulateArgs::kMaxThreads,
                   "Monte Carlo worker threads (0: one per core)");
  addIntegerOption(sweep, "--print-scene", sweep_args.print_scene, 0, 9999999,
                   "Print case N's scene file (its overrides put in) to stdout and run nothing")
      ->default_str("");
  sweep->add_flag("-q,--quiet", sweep_args.quiet, "No progress on stderr");
  sweep->require_subcommand(0, 1);
  CLI::App* merge = sweep->add_subcommand(
      "merge", "Join the shard files in DIR into DIR/table.csv and DIR/table.json, one row per "
               "case. Exit 0 when written, 2 when a case is missing or the files are bad.");
  merge->add_option("DIR", merge_args.dir, "The --out folder of the sweep")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }

  try {
    if (*demo) {
      struct ReleaseCaches {
        ~ReleaseCaches() { viscon::releaseDrawingCaches(); }
      } release;
      return runDemo(demo_args);
    }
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
    if (*servo) return runServo(servo_args);
    if (*merge) return runSweepMerge(merge_args);
    if (*sweep) {
      if (sweep_args.spec.empty() || (sweep_args.out.empty() && sweep_args.print_scene < 0))
        throw viscon::InputError("sweep: expected SPEC and --out DIR (or `sweep merge DIR`)");
      return runSweep(sweep_args);
    }
    if (*validate) return runValidate(validate_args);
    std::fputs(app.help().c_str(), stdout);
    return kExitOk;
  } catch (const viscon::SceneReadError& e) {
    // Warnings first: a misspelt key is often what caused the error.
    for (const std::string& w : e.warnings())
      std::fprintf(stderr, "viscon: warning: %s\n", w.c_str());
    std::fprintf(stderr, "viscon: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const viscon::InputError& e) {
    std::fprintf(stderr, "viscon: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "viscon: internal error: %s\n", e.what());
    return kExitInternal;
  }
}
