// The servo-examples hook of `viscon demo` (demo_extensions.h): every `*servo*.yaml` task
// of the examples folder run by viscon::servo's runner (`viscon servo`'s library side).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "demo_extensions.h"

#if __has_include("viscon/servo/servo_task.h")
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/servo/servo_task.h"
#define VISCON_DEMO_HAS_SERVO 1
#endif

namespace viscon::app {

#ifdef VISCON_DEMO_HAS_SERVO

std::optional<std::vector<ServoExampleRun>> runServoExamples(const std::string& examples_dir,
                                                             const TrialProgress& progress,
                                                             std::string* why) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(examples_dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.find("servo") != std::string::npos &&
        e.path().extension() == ".yaml")
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    if (why) *why = "no servo example files (*servo*.yaml) in " + examples_dir;
    return std::nullopt;
  }
  ServoRunOptions options;
  std::string no_render;
  options.world =
      physics::offscreenAvailable(&no_render) ? ServoWorld::kPhysics : ServoWorld::kKinematic;
  std::vector<ServoExampleRun> runs;
  if (progress) progress(0, files.size());
  for (const std::string& file : files) {
    ServoExampleRun run;
    run.file = fs::path(file).filename().string();
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<ServoTask> task;
    std::optional<ServoReport> ran;
    try {
      task = readServoTask(file);
      ran = runServoTask(*task, options);
    } catch (const std::exception& e) {
      // A bad example is a row of the report, not the end of the demo.
      run.name = task ? task->name : fs::path(file).stem().string();
      run.law = task ? std::string(toString(task->law)) : "?";
      run.status = "error";
      run.summary = e.what();
      run.wall_ms =
          1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      runs.push_back(std::move(run));
      if (progress) progress(runs.size(), files.size());
      continue;
    }
    const ServoReport& report = *ran;
    run.name = task->name;
    run.law = std::string(toString(task->law));
    run.world = std::string(toString(report.world));
    run.status = std::string(toString(report.outcome));
    run.success = report.outcome == ServoOutcome::kSuccess;
    run.simulated_s = report.sim_time;
    run.wall_ms =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char buf[256];
    std::snprintf(buf, sizeof buf, "image error max %.2f px, rms %.2f px, final %.2f px",
                  report.image_px.max, report.image_px.rms, report.image_px.final);
    run.summary = buf;
    if (report.drift_px) {
      std::snprintf(buf, sizeof buf, "; without correction max %.1f px", report.drift_px->max);
      run.summary += buf;
    }
    if (!report.message.empty()) run.summary += "; " + report.message;
    runs.push_back(std::move(run));
    if (progress) progress(runs.size(), files.size());
  }
  return runs;
}

#else

std::optional<std::vector<ServoExampleRun>> runServoExamples(const std::string& /*examples_dir*/,
                                                             const TrialProgress& /*progress*/,
                                                             std::string* why) {
  if (why) *why = "this build has no servo task runner (viscon/servo/servo_task.h)";
  return std::nullopt;
}

#endif

}  // namespace viscon::app
