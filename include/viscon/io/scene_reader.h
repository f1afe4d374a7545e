// Reading and validating scene files (YAML, DESIGN §8).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "viscon/scene/scene.h"

namespace viscon {

/// A scene with the warnings its file produced (unknown keys, ignored values).
struct SceneReadResult {
  Scene scene;
  /// Each warning reads "FILE:LINE:COL: KEY: what was ignored and why".
  std::vector<std::string> warnings;
};

/// Parses and fully validates the scene in `yaml_text`; `source` names it in messages
/// (usually the file name). Throws InputError whose message reads
/// "SOURCE:LINE:COL: KEY: problem; expected FORM" for: YAML syntax errors, a missing
/// required key, a value of the wrong type or out of range, an unsupported version, an
/// invalid polygon (self-intersecting, clockwise, zero area, repeated vertices), a start
/// or goal outside the bounds, a feature behind the camera, a camera with no sensor, a
/// duplicate name, or vision sensing without a camera. Unknown keys produce warnings.
SceneReadResult parseScene(std::string_view yaml_text, const std::string& source);

/// Reads the file at `path` (InputError when it cannot be read) and parses it.
SceneReadResult readSceneFile(const std::string& path);

}  // namespace viscon
