#include "validate_command.h"

#include <cstdio>

#include "exit_codes.h"
#include "interrupt.h"
#include "scene_checks.h"
#include "viscon/io/scene_reader.h"

namespace viscon::app {

int runValidate(const ValidateArgs& args) {
  setActivity("validating " + args.scene);
  const SceneReadResult r = readSceneFile(args.scene);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "viscon: warning: %s\n", w.c_str());
  const Scene& s = r.scene;
  checkedProblem(s, args.scene, s.planner.sensing);
  std::printf("%s: scene '%s' is valid: %zu obstacle(s), %s robot, %s, %zu feature(s), "
              "goal %s, sensing",
              args.scene.c_str(), s.name.c_str(), s.obstacles.size(),
              s.robot.isPoint() ? "point" : "polygonal", s.camera ? "camera" : "no camera",
              s.features.size(), s.goal.kind == SceneGoal::Kind::kEdge ? "edge" : "region");
  for (Sensing m : s.planner.sensing) std::printf(" %s", std::string(toString(m)).c_str());
  std::printf("\n");
  if (args.strict && !r.warnings.empty()) {
    std::fprintf(stderr, "viscon: error: %zu warning(s) with --strict\n", r.warnings.size());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace viscon::app
