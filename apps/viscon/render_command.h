// `viscon render`: pictures of a scene file as SVG and/or PNG.
#pragma once

#include <string>

namespace viscon::app {

struct RenderArgs {
  std::string scene;  ///< scene file (YAML)
  std::string svg;    ///< SVG output path; empty: none
  std::string png;    ///< PNG output path; empty: none
  bool cspace = false;
};

/// Reads the scene (warnings to stderr), draws it and writes the requested files; with
/// neither svg nor png, writes SCENE's basename with .svg into the current folder.
/// Returns the exit status; throws InputError for bad input (the caller maps it to 2).
int runRender(const RenderArgs& args);

}  // namespace viscon::app
