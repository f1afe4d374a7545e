#include "viscon/scene/scene.h"

#include <algorithm>

namespace viscon {

bool ScenePlanner::uses(Sensing s) const {
  return std::find(sensing.begin(), sensing.end(), s) != sensing.end();
}

const SceneFeature* Scene::feature(const std::string& feature_name) const {
  for (const SceneFeature& f : features)
    if (f.name == feature_name) return &f;
  return nullptr;
}

std::string_view toString(Sensing s) {
  switch (s) {
    case Sensing::kForce: return "force";
    case Sensing::kPosition: return "position";
    case Sensing::kVision: return "vision";
  }
  return "unknown";
}

std::optional<Sensing> parseSensing(std::string_view text) {
  if (text == "force") return Sensing::kForce;
  if (text == "position") return Sensing::kPosition;
  if (text == "vision") return Sensing::kVision;
  return std::nullopt;
}

}  // namespace viscon
