// Reading and validating scene files (YAML, DESIGN §8).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "viscon/common/error.h"
#include "viscon/scene/scene.h"

namespace viscon {

/// A scene with the warnings its file produced (unknown keys, ignored values).
struct SceneReadResult {
  Scene scene;
  /// Each warning reads "FILE:LINE:COL: KEY: what was ignored and why".
  std::vector<std::string> warnings;
};

/// A scene file that could not be read, with the warnings found before the error: a
/// misspelt key (`camra:`) is often the cause of the error that follows (a feature with
/// no camera), so callers print these warnings first.
class SceneReadError : public InputError {
 public:
  SceneReadError(const std::string& message, std::vector<std::string> warnings)
      : InputError(message), warnings_(std::move(warnings)) {}
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::vector<std::string> warnings_;
};

/// Parses and fully validates the scene in `yaml_text`; `source` names it in messages
/// (usually the file name). Throws InputError whose message reads
/// "SOURCE:LINE:COL: KEY: problem; expected FORM" for: YAML syntax errors, a missing
/// required key, a value of the wrong type or out of range, an unsupported version, an
/// invalid polygon (self-intersecting, clockwise, zero area, repeated vertices), a start
/// or goal outside the bounds, a feature behind the camera, a camera with no sensor, a
/// duplicate name, vision sensing without a camera, a coordinate or length beyond 1e6 m
/// in magnitude, a key given twice in one mapping (naming both lines), a key that is not a
/// plain name, or a second YAML document. Unknown keys produce warnings (with a "did you
/// mean" for near misses); when reading fails, the error is a SceneReadError that carries
/// the warnings found before it.
SceneReadResult parseScene(std::string_view yaml_text, const std::string& source);

/// Reads the file at `path` (InputError when it is missing, unreadable or a directory) and
/// parses it.
SceneReadResult readSceneFile(const std::string& path);

}  // namespace viscon
