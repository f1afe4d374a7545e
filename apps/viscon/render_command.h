// `viscon render`: pictures of a scene file as SVG and/or PNG.
#pragma once

#include <string>

namespace viscon::app {

struct RenderArgs {
  std::string scene;  ///< scene file (YAML)
  std::string plan;   ///< plan file (viscon-plan/1 JSON) drawn over the scene; empty: none
  std::string svg;    ///< SVG output path; empty: none
  std::string png;    ///< PNG output path; empty: none
  bool cspace = false;
};

/// Reads the scene (warnings to stderr), draws it (with the plan's preimages, commanded
/// cones and expected sets when a plan file is given) and writes the requested files; with
/// neither svg nor png, writes SCENE's basename with .svg into the current folder.
/// Returns the exit status; throws InputError for bad input (the caller maps it to 2).
int runRender(const RenderArgs& args);

}  // namespace viscon::app
