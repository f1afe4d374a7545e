#include "demo_command.h"

#include <sys/utsname.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "demo_extensions.h"
#include "demo_report.h"
#include "exit_codes.h"
#include "interrupt.h"
#include "plan_text.h"
#include "progress.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/common/output_files.h"
#include "viscon/io/plan_json.h"
#include "viscon/io/scene_reader.h"
#include "viscon/sim/executor.h"
#include "viscon/sim/results_json.h"
#include "viscon/viz/plan_picture.h"
#include "viscon/viz/scene_drawing.h"
#include "viscon/planning/vision_force_preimage.h"

#ifndef VISCON_EXAMPLES_DIR
#define VISCON_EXAMPLES_DIR "examples"
#endif

namespace viscon::app {

namespace fs = std::filesystem;

namespace {

std::string resolveExamples(const std::string& given) {
  if (!given.empty()) {
    if (!fs::exists(fs::path(given) / "fig3.yaml"))
      throw InputError("--examples '" + given + "': no fig3.yaml there");
    return given;
  }
  for (const char* dir : {"examples", VISCON_EXAMPLES_DIR})
    if (fs::exists(fs::path(dir) / "fig3.yaml")) return dir;
  throw InputError(
      "viscon demo: cannot find the examples folder (fig3.yaml): run it from the source tree "
      "or give --examples DIR");
}

std::string machineLine() {
  std::string cpu;
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  utsname u{};
  uname(&u);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%u core(s)%s%s, %s %s", std::thread::hardware_concurrency(),
                cpu.empty() ? "" : " of ", cpu.c_str(), u.sysname, u.release);
  return buf;
}

std::string percent(std::size_t k, std::size_t n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f %%", n ? 100.0 * double(k) / double(n) : 0.0);
  return buf;
}

// "fig3.vision" -> "fig3_vision".
std::string fileStem(std::string key) {
  for (char& ch : key)
    if (ch == '.') ch = '_';
  return key;
}

struct SceneCase {
  std::string name;  // fig3, fig4
  Scene scene;
  std::optional<PlanningProblem> problem;
};

}  // namespace

int runDemo(const DemoArgs& args) {
  if (args.trials == 0) throw InputError("--trials: expected a positive number of trials");
  if (!(args.timeout_s > 0)) throw InputError("--timeout: expected a positive number of seconds");
  const auto t_start = std::chrono::steady_clock::now();
  const std::string examples = resolveExamples(args.examples);
  // The folder's parents are created now; its files are written into a temporary folder
  // beside it and appear together at the end (OutputFiles).
  std::error_code ec;
  const fs::path parent = fs::path(args.out).lexically_normal().parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) throw InputError("--out " + args.out + ": cannot create its folder: " + ec.message());
  OutputFiles outputs;
  outputs.addFolder(args.out, "--out");
  const std::string staged = outputs.temporary(args.out);
  const auto outPath = [&](const std::string& name) { return (fs::path(staged) / name).string(); };

  PhaseProgress progress(args.quiet);
  DemoResults r;
  r.trials = args.trials;
  r.physics_trials = args.physics_trials;
  r.puma_trials = args.puma_trials;
  r.seed = args.seed;
  r.machine = machineLine();
  r.command = "viscon demo --out " + args.out;

  // Figs. 1 and 2: the camera model, a visual constraint surface and the correction.
  progress.begin("Figs. 1 and 2");
  {
    Canvas f1 = drawRuledSurface(paperFigure1Scene(), &r.fig1);
    Canvas f2 = drawCorrection(paperFigure2Scene(), &r.fig2);
    char c1[256], c2[256];
    std::snprintf(
        c1, sizeof c1,
        "Fig. 1: the visual constraint surface of a block's top front edge (eq. 2), "
        "seen in perspective. Every one of the %d samples S(\u03c4, \u03bb) projects onto "
        "the edge's image X\u2032(\u03c4) (largest deviation %.1e px).",
        r.fig1.samples, r.fig1.max_deviation_px);
    std::snprintf(c2, sizeof c2,
                  "Fig. 2: P\u0302 is seen at p\u2032 but should be seen at p\u0302\u2032; the "
                  "correction \u1e57 = \u1e57\u2032 / X\u2032\u2096 parallel to the image line "
                  "moves it onto the desired ray (image residual %.1e m).",
                  r.fig2.residual);
    r.figures.push_back({"fig1", c1, std::move(f1)});
    r.figures.push_back({"fig2", c2, std::move(f2)});
  }
  char line[256];
  std::snprintf(line, sizeof line, "%d surface samples, max %.1e px; Fig. 2 residual %.1e m",
                r.fig1.samples, r.fig1.max_deviation_px, r.fig2.residual);
  r.phases.emplace_back("Figs. 1 and 2", progress.end(line));

  // Planning: fig3 and fig4, with the scene's sensing (vision + force) and force only.
  std::vector<SceneCase> cases;
  for (const char* name_text : {"fig3", "fig4"}) {
    const std::string name = name_text;
    const std::string file = (fs::path(examples) / (name + ".yaml")).string();
    SceneCase c{name, readSceneFile(file).scene, std::nullopt};
    c.problem.emplace(makeProblem(c.scene));
    cases.push_back(std::move(c));
  }
  for (SceneCase& c : cases) {
    for (const bool vision : {true, false}) {
      DemoPlanRun run;
      run.key = c.name + (vision ? ".vision" : ".force");
      run.scene = c.scene.name;
      run.sensing = vision ? "vision + force" : "force only";
      PlannerOptions po;
      po.timeout_s = args.timeout_s;
      if (!vision) po.sensing = std::vector<Sensing>{Sensing::kForce, Sensing::kPosition};
      const int max_steps = c.problem->max_steps;
      po.progress = [&](int level, std::size_t nodes, std::size_t bps) {
        char d[96];
        std::snprintf(d, sizeof d, "level %d/%d, %zu preimages, %zu backprojections", level,
                      max_steps, nodes, bps);
        progress.update(double(level) / max_steps, d);
      };
      const std::string phase = "plan " + c.name + ", " + run.sensing;
      progress.begin(phase);
      run.plan = plan(*c.problem, c.scene.name, po);
      run.plan_file = fileStem(run.key) + ".plan.json";
      writePlanFile(run.plan, outPath(run.plan_file));
      if (run.plan.status == PlanStatus::kFound)
        std::snprintf(line, sizeof line, "found, %zu step(s), %.0f ms", run.plan.steps.size(),
                      run.plan.planning_ms);
      else
        std::snprintf(line, sizeof line, "%s, %.0f ms",
                      std::string(toString(run.plan.status)).c_str(), run.plan.planning_ms);
      r.phases.emplace_back(phase, progress.end(line));
      r.plans.push_back(std::move(run));
    }
  }
  const SceneCase& fig3 = cases[0];
  const SceneCase& fig4 = cases[1];
  const auto sceneOf = [&](const DemoPlanRun& run) -> const Scene& {
    return run.scene == fig3.scene.name ? fig3.scene : fig4.scene;
  };

  // Fig. 4: the one-step preimage of G with and without goal-driven vision + force.
  progress.begin("Fig. 4 preimages");
  r.fig4 = visionForcePreimage(*fig4.problem, PlannerOptions{});
  {
    const double a0 = r.fig4->area_without.area(), a1 = r.fig4->area_with.area();
    std::snprintf(line, sizeof line, "area %.4g -> %.4g m^2 (x%.1f)", a0, a1,
                  a0 > 0 ? a1 / a0 : 0.0);
  }
  r.phases.emplace_back("Fig. 4 preimages", progress.end(line));

  // Model-world Monte Carlo of every found plan.
  bool all_succeeded = true;
  for (DemoPlanRun& run : r.plans) {
    if (run.plan.status != PlanStatus::kFound) continue;
    const Scene& scene = sceneOf(run);
    const std::string phase = "simulate " + run.key + ", model world";
    progress.begin(phase);
    const Executor executor(scene, run.plan);
    MonteCarloOptions mo;
    mo.trials = args.trials;
    mo.seed = args.seed;
    mo.progress = [&](std::size_t done, std::size_t total) {
      char d[64];
      std::snprintf(d, sizeof d, "%zu/%zu trials", done, total);
      progress.update(double(done) / double(total), d);
    };
    run.model = runMonteCarlo(executor, mo);
    run.model_file = fileStem(run.key) + ".results.json";
    writeResultsFile(*run.model, outPath(run.model_file));
    if (!run.model->failures.empty()) all_succeeded = false;
    std::snprintf(line, sizeof line, "%zu/%zu succeeded (%s), %.4f ms/trial", run.model->successes,
                  run.model->trials, percent(run.model->successes, run.model->trials).c_str(),
                  run.model->ms_per_trial);
    r.phases.emplace_back(phase, progress.end(line));
  }

  // Physics world, through its hook: a modest number of trials, or the reason it is not run.
  for (DemoPlanRun& run : r.plans) {
    if (run.plan.status != PlanStatus::kFound) continue;
    const Scene& scene = sceneOf(run);
    const std::string phase = "simulate " + run.key + ", physics world";
    progress.begin(phase);
    run.physics = runPhysicsTrials(
        scene, run.plan, args.physics_trials, args.seed,
        [&](std::size_t done, std::size_t total) {
          progress.update(double(done) / double(total), std::to_string(done) + " trials");
        },
        &run.physics_note);
    if (run.physics) {
      run.physics_file = fileStem(run.key) + ".physics.json";
      writeResultsFile(*run.physics, outPath(run.physics_file));
      std::snprintf(line, sizeof line, "%zu/%zu succeeded", run.physics->successes,
                    run.physics->trials);
    } else {
      std::snprintf(line, sizeof line, "not run");
    }
    r.phases.emplace_back(phase, progress.end(line));
  }

  // The PUMA 560 executing fig3's vision + force plan, through its hook.
  if (const DemoPlanRun* f3 = r.find("fig3.vision"); f3 && f3->plan.status == PlanStatus::kFound) {
    const std::string phase = "simulate fig3.vision, PUMA 560";
    progress.begin(phase);
    r.puma = runPumaTrials(
        fig3.scene, f3->plan, args.puma_trials, args.seed, staged, "puma_fig3",
        [&](std::size_t done, std::size_t total) {
          progress.update(double(done) / double(total), std::to_string(done) + " trials");
        },
        &r.puma_note);
    if (r.puma) {
      writeResultsFile(r.puma->results, outPath("fig3_vision.puma.json"));
      for (const std::string& name : r.puma->frames) {
        std::ifstream in(outPath(name), std::ios::binary);
        r.puma_frames.emplace_back(name, std::string(std::istreambuf_iterator<char>(in), {}));
      }
      std::snprintf(line, sizeof line, "%zu/%zu succeeded", r.puma->results.successes,
                    r.puma->results.trials);
    } else {
      std::snprintf(line, sizeof line, "not run");
    }
    r.phases.emplace_back(phase, progress.end(line));
  }

  // The PUMA 560 servo examples, through their hook.
  progress.begin("servo examples");
  r.servo = runServoExamples(
      examples,
      [&](std::size_t done, std::size_t total) {
        progress.update(total ? double(done) / double(total) : 1.0,
                        std::to_string(done) + "/" + std::to_string(total) + " examples");
      },
      &r.servo_note);
  r.phases.emplace_back("servo examples",
                        progress.end(r.servo ? std::to_string(r.servo->size()) + " run(s)"
                                             : std::string("not available")));

  // Figs. 3 and 4 and the trial pictures.
  progress.begin("draw and write figures");
  const auto planPicture = [&](const SceneCase& c, const DemoPlanRun& run, bool trials,
                               const std::string& title) {
    SceneDrawOptions so;
    Canvas canvas = makeSceneCanvas(c.scene, so);
    canvas.setTitle(title);
    drawScene(canvas, c.scene, so);
    drawPlan(canvas, c.scene, run.plan);
    if (trials && run.model) {
      std::vector<TrajectoryDrawing> paths;
      for (const TrialPath& p : run.model->paths) paths.push_back({p.points, p.success});
      drawTrajectories(canvas, paths);
    }
    return canvas;
  };
  const DemoPlanRun* f3 = r.find("fig3.vision");
  if (f3 && f3->plan.status == PlanStatus::kFound) {
    std::snprintf(line, sizeof line,
                  "Fig. 3: the planner's %zu-step vision + force plan for examples/fig3.yaml: "
                  "preimages P1\u2013P%zu shaded, commanded cones v1\u2013v%zu, expected sets E.",
                  f3->plan.steps.size(), f3->plan.steps.size(), f3->plan.steps.size());
    r.figures.push_back(
        {"fig3", line, planPicture(fig3, *f3, false, "Fig. 3: fig3, vision + force plan")});
    if (f3->model) {
      std::snprintf(
          line, sizeof line,
          "fig3, vision + force: %zu of the %zu model-world trials drawn (successes green, "
          "failures red).",
          f3->model->paths.size(), f3->model->trials);
      r.figures.push_back(
          {"fig3_trials", line, planPicture(fig3, *f3, true, "fig3: model-world trials")});
    }
  }
  // The force-only plan beside it (paper §6: force alone needs more steps).
  const DemoPlanRun* f3f = r.find("fig3.force");
  if (f3f && f3f->plan.status == PlanStatus::kFound) {
    std::snprintf(line, sizeof line,
                  "Fig. 3, force only: the planner's %zu-step plan for examples/fig3.yaml "
                  "(no vision; one step ends when contact is lost at the block's corner).",
                  f3f->plan.steps.size());
    r.figures.push_back({"fig3_force", line,
                         planPicture(fig3, *f3f, false, "Fig. 3: fig3, force-only plan")});
  }
  if (r.puma && f3) {
    Canvas canvas = planPicture(fig3, *f3, false, "fig3: the PUMA 560's trials in the plane");
    std::vector<TrajectoryDrawing> paths;
    for (const TrialPath& p : r.puma->results.paths) paths.push_back({p.points, p.success});
    drawTrajectories(canvas, paths);
    std::snprintf(line, sizeof line,
                  "fig3, vision + force, executed by the PUMA 560: the true P\u0302 of its %zu "
                  "trials in the scene's plane (successes green, failures red).",
                  r.puma->results.paths.size());
    r.figures.push_back({"puma_fig3", line, std::move(canvas)});
  }
  for (const bool with : {false, true}) {
    SceneDrawOptions so;
    Canvas canvas = makeSceneCanvas(fig4.scene, so);
    canvas.setTitle(with ? "Fig. 4: preimage of G with vision + force"
                         : "Fig. 4: preimage of G, compliant move alone");
    drawScene(canvas, fig4.scene, so);
    drawVisionForcePreimage(canvas, fig4.scene, *r.fig4, with);
    const double a = with ? r.fig4->area_with.area() : r.fig4->area_without.area();
    std::snprintf(line, sizeof line,
                  "Fig. 4 (%s): one-step preimage of G for v* = %s, area %.4g m^2.",
                  with ? "with vision + force" : "without vision + force",
                  format(r.fig4->velocity).c_str(), a);
    r.figures.push_back({with ? "fig4_with" : "fig4_without", line, std::move(canvas)});
  }
  const DemoPlanRun* f4 = r.find("fig4.vision");
  if (f4 && f4->plan.status == PlanStatus::kFound) {
    std::snprintf(line, sizeof line,
                  "fig4: the planner's %zu-step vision + force plan with model-world trials.",
                  f4->plan.steps.size());
    r.figures.push_back(
        {"fig4_plan", line, planPicture(fig4, *f4, true, "fig4: vision + force plan and trials")});
  }
  for (const DemoFigure& f : r.figures) {
    f.canvas.writePng(outPath(f.id + ".png"));
    f.canvas.writeSvg(outPath(f.id + ".svg"));
  }
  r.phases.emplace_back("draw and write figures",
                        progress.end(std::to_string(r.figures.size()) + " figures"));

  r.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const std::string report = (fs::path(args.out) / "report.html").string();
  {
    std::ofstream out(outPath("report.html"), std::ios::binary);
    const std::string html = reportHtml(r);
    out.write(html.data(), static_cast<std::streamsize>(html.size()));
    if (!out) throw InputError(report + ": cannot write the report");
  }
  setActivity("writing the demo's files into " + args.out);
  outputs.commit();
  std::fputs(summaryTable(r).c_str(), stdout);
  std::printf("wrote %s (%zu figures as PNG and SVG, plan and results JSON) in %.1f s\n",
              report.c_str(), r.figures.size(), r.total_s);

  if (!(r.fig1.max_deviation_px < 1e-6) || !(std::abs(r.fig2.residual) < 1e-12)) {
    std::fprintf(stderr, "viscon demo: a figure's check failed (Fig. 1: %.2e px, Fig. 2: %.2e m)\n",
                 r.fig1.max_deviation_px, r.fig2.residual);
    return kExitInternal;
  }
  if (!all_succeeded) {
    std::fprintf(stderr,
                 "viscon demo: some model-world trials of a found plan failed (see the report)\n");
    return kExitTrialsFailed;
  }
  return kExitOk;
}

}  // namespace viscon::app
