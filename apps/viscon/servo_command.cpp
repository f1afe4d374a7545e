#include "servo_command.h"

#include <cstdio>
#include <filesystem>

#include "exit_codes.h"
#include "interrupt.h"
#include "viscon/common/error.h"
#include "viscon/common/output_files.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/servo/servo_task.h"
#include "viscon/vision/frame_overlay.h"

namespace viscon::app {

namespace {

// The world `name` asks for (auto: physics when offscreen rendering works, else kinematic
// with a note saying why).
ServoWorld chooseWorld(const std::string& name) {
  std::string why;
  if (name == "physics") {
    if (!physics::offscreenAvailable(&why))
      throw InputError("--world physics: offscreen rendering is unavailable: " + why);
    return ServoWorld::kPhysics;
  }
  if (name == "kinematic") return ServoWorld::kKinematic;
  if (name != "auto")
    throw InputError("--world: unknown world '" + name + "' (expected auto, physics or kinematic)");
  if (physics::offscreenAvailable(&why)) return ServoWorld::kPhysics;
  std::fprintf(stderr,
               "viscon: note: offscreen rendering is unavailable (%s); running the kinematic "
               "world instead\n",
               why.c_str());
  return ServoWorld::kKinematic;
}

}  // namespace

int runServo(const ServoArgs& args) {
  if (args.frame_every < 1) throw InputError("--frame-every: expected a positive number");
  ServoRunOptions options;
  options.world = chooseWorld(args.world);
  const bool frames = !args.frames.empty() && options.world == ServoWorld::kPhysics;
  if (!args.frames.empty() && !frames)
    std::fprintf(stderr, "viscon: note: --frames needs the physics world; no frames written\n");
  OutputFiles outputs;  // checked now, written all or nothing at the end
  if (!args.json.empty()) outputs.add(args.json, "--json");
  if (frames) outputs.addFolder(args.frames, "--frames");
  outputs.refuseInput(args.task, "the task");
  setActivity("reading " + args.task);
  const ServoTask task = readServoTask(args.task);
  if (frames) {
    const std::string staged = outputs.temporary(args.frames);
    options.on_frame = [&, staged](const ServoFrameOut& f) {
      if (f.index % args.frame_every != 0) return;
      vision::Overlay o;
      if (f.marker) o.markers.push_back(*f.marker);
      if (f.target) o.targets.push_back(*f.target);
      for (const auto& [a, b] : f.edges) o.lines.push_back({a, b});
      o.points = f.edge_points;
      o.caption = f.caption;
      char name[64];
      std::snprintf(name, sizeof name, "frame_%05ld.png", f.index);
      vision::writeOverlayPng((std::filesystem::path(staged) / name).string(),
                              vision::ImageView{f.width, f.height, f.rgb}, o);
    };
  }
  if (!args.quiet)
    std::printf("viscon servo: task '%s' (%s) in the %s world\n", task.name.c_str(),
                std::string(toString(task.law)).c_str(),
                std::string(toString(options.world)).c_str());
  setActivity("running servo task '" + task.name + "'");
  const ServoReport report = runServoTask(task, options);
  setActivity("writing the outputs of servo task '" + task.name + "'");
  if (args.quiet) {
    std::printf("task '%s': %s — %s\n", report.task.c_str(),
                std::string(toString(report.outcome)).c_str(), report.message.c_str());
  } else {
    std::fputs(report.summary().c_str(), stdout);
  }
  if (!args.json.empty()) outputs.write(args.json, report.json());
  outputs.commit();
  return report.outcome == ServoOutcome::kSuccess ? kExitOk : kExitServoFailed;
}

}  // namespace viscon::app
