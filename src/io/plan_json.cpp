#include "viscon/io/plan_json.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "viscon/common/error.h"

namespace viscon {

namespace {

using nlohmann::ordered_json;

ordered_json point(const Vec2& p) { return ordered_json::array({p.x(), p.y()}); }

ordered_json ring(const Polygon& p) {
  ordered_json a = ordered_json::array();
  for (const Vec2& v : p.vertices()) a.push_back(point(v));
  return a;
}

ordered_json region(const PolygonSet& set) {
  ordered_json a = ordered_json::array();
  for (const PolygonWithHoles& p : set.polygons()) {
    ordered_json holes = ordered_json::array();
    for (const Polygon& h : p.holes()) holes.push_back(ring(h));
    a.push_back({{"outer", ring(p.outer())}, {"holes", holes}});
  }
  return a;
}

ordered_json segments(const std::vector<Segment>& s) {
  ordered_json a = ordered_json::array();
  for (const Segment& x : s) a.push_back(ordered_json::array({point(x.a), point(x.b)}));
  return a;
}

ordered_json terminate(const PlanStep& s) {
  switch (s.stop) {
    case StopOn::kContact:
      if (s.stop_normal.norm() > 0.0)
        return {{"on", "contact_normal"},
                {"normal", point(s.stop_normal)},
                {"cone_deg", s.stop_normal_cone * 180.0 / std::numbers::pi}};
      return {{"on", "contact"}};
    case StopOn::kStick: return {{"on", "stick"}};
    case StopOn::kCrossing: return {{"on", "visual"}, {"surface", s.stop_surface}};
    case StopOn::kRegion: return {{"on", "position"}, {"region", region(s.stop_region)}};
    case StopOn::kRelease: return {{"on", "release"}, {"travel", s.stop_travel}};
  }
  return {};
}

}  // namespace

std::string planToJson(const Plan& plan) {
  ordered_json j;
  j["format"] = "viscon-plan/1";
  j["scene"] = plan.scene;
  j["status"] = std::string(toString(plan.status));
  ordered_json sensing = ordered_json::array();
  for (const Sensing s : plan.sensing) sensing.push_back(std::string(toString(s)));
  j["sensing"] = sensing;
  j["planning_ms"] = std::round(plan.planning_ms * 1000.0) / 1000.0;
  if (!plan.message.empty()) j["message"] = plan.message;
  j["backprojections"] = plan.backprojections;
  ordered_json steps = ordered_json::array();
  for (const PlanStep& s : plan.steps) {
    ordered_json step;
    if (s.action == PlanStep::Action::kMove) {
      step["action"] = "move";
      step["velocity"] = point(s.velocity);
    } else if (s.action == PlanStep::Action::kVisualCompliant) {
      step["action"] = "visual_compliant";
      // The target: the goal's centre (configuration coordinates).
      if (!s.expected_segments.empty())
        step["target"] = point(0.5 * (s.expected_segments.front().a + s.expected_segments.front().b));
    } else {
      step["action"] = "along_surface";
      step["surface"] = s.surface;
      step["direction"] = s.toward_camera ? "toward_camera" : "away_from_camera";
      step["velocity"] = point(s.velocity);
    }
    step["terminate"] = terminate(s);
    ordered_json expected;
    if (!s.expected_segments.empty()) expected["segments"] = segments(s.expected_segments);
    if (!s.expected_region.empty()) expected["region"] = region(s.expected_region);
    step["expected"] = expected;
    if (s.action == PlanStep::Action::kMove) {
      step["preimage"] = region(s.preimage);
      step["preimage_area"] = s.preimage.area();
    } else {
      step["preimage_segments"] = segments(s.preimage_segments);
      step["preimage_length"] = s.preimageSize();
    }
    steps.push_back(step);
  }
  j["steps"] = steps;
  return j.dump(2);
}

void writePlanFile(const Plan& plan, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the plan file");
  out << planToJson(plan) << '\n';
  if (!out) throw InputError(path + ": writing the plan file failed");
}

}  // namespace viscon
