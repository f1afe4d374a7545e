#include "render_command.h"

#include <cstdio>
#include <filesystem>
#include <utility>

#include "exit_codes.h"
#include "interrupt.h"
#include "viscon/common/error.h"
#include "viscon/common/output_files.h"
#include "viscon/io/plan_reader.h"
#include "viscon/io/scene_reader.h"
#include "viscon/viz/plan_picture.h"
#include "viscon/viz/scene_drawing.h"

namespace viscon::app {

int runRender(const RenderArgs& args) {
  std::string svg = args.svg;
  if (svg.empty() && args.png.empty())
    svg = std::filesystem::path(args.scene).stem().string() + ".svg";
  OutputFiles outputs;  // checked now, written all or nothing at the end
  if (!svg.empty()) outputs.add(svg, args.svg.empty() ? "the picture" : "--svg");
  if (!args.png.empty()) outputs.add(args.png, "--png");
  outputs.refuseInput(args.scene, "the scene");
  if (!args.plan.empty()) outputs.refuseInput(args.plan, "the plan");
  setActivity("drawing " + args.scene);
  const SceneReadResult read = readSceneFile(args.scene);
  for (const std::string& w : read.warnings)
    std::fprintf(stderr, "viscon: warning: %s\n", w.c_str());

  SceneDrawOptions options;
  options.cspace = args.cspace;
  SceneDrawReport report;
  Canvas canvas = renderScene(read.scene, options, &report);
  for (const std::string& note : report.notes)
    std::fprintf(stderr, "viscon: note: %s\n", note.c_str());
  if (!args.plan.empty()) {
    const Plan plan = readPlanFile(args.plan);
    if (plan.scene != read.scene.name)
      throw InputError(args.plan + ": the plan is for scene '" + plan.scene + "', not for scene '" +
                       read.scene.name + "' of " + args.scene);
    const PlanDrawReport drawn = drawPlan(canvas, read.scene, plan);
    std::printf("drew plan %s (%s, %zu step(s)): %d preimage(s), %d cone(s), %d expected set(s)\n",
                args.plan.c_str(), std::string(toString(plan.status)).c_str(), plan.steps.size(),
                drawn.preimages, drawn.cones, drawn.expected_sets);
  }

  if (!svg.empty()) outputs.write(svg, canvas.svg());
  if (!args.png.empty()) outputs.write(args.png, canvas.png());
  outputs.commit();
  for (const std::string* f : {&std::as_const(svg), &args.png})
    if (!f->empty()) std::printf("wrote %s\n", f->c_str());
  return kExitOk;
}

}  // namespace viscon::app
