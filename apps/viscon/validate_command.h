// `viscon validate`: read a scene and run every check that needs no planning.
#pragma once

#include <string>

namespace viscon::app {

struct ValidateArgs {
  std::string scene;    ///< scene file (YAML)
  bool strict = false;  ///< warnings (unknown keys) are errors too
};

/// Returns 0 when the scene is valid, 2 with --strict and warnings; throws InputError
/// (the caller maps it to 2) for what `plan` would reject before planning: a malformed
/// scene (scene_reader.h) or one that cannot be planned (scene_checks.h).
int runValidate(const ValidateArgs& args);

}  // namespace viscon::app
