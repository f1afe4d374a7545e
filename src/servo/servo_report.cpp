// ServoReport's summary and JSON (nlohmann_json).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "viscon/servo/servo_task.h"

namespace viscon {

std::string ServoReport::summary() const {
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "task '%s' (%s, %s world): %s — %s\n", task.c_str(),
                std::string(toString(law)).c_str(), std::string(toString(world)).c_str(),
                std::string(toString(outcome)).c_str(), message.c_str());
  out += buf;
  if (law == ServoLawKind::kVisionForce) {
    std::snprintf(buf, sizeof buf,
                  "  converged %d/%d starts (%d with the nominal pointing away), worst |P̂ − Ĝ| "
                  "%.3f mm, final image distance %.3f px, final force %.2f N\n",
                  converged, starts, away, worst_miss_mm, image_px.final, final_force);
    out += buf;
  } else if (law == ServoLawKind::kGuardedStop) {
    std::snprintf(
        buf, sizeof buf,
        "  stop %.3f mm from the exact crossing; its image %.3f px from the edge's image\n",
        stop_error_mm, image_px.final);
    out += buf;
  } else {
    std::snprintf(buf, sizeof buf,
                  "  image error: max %.3f px, RMS %.3f px, final %.3f px; travel %.3f m\n",
                  image_px.max, image_px.rms, image_px.final, travel);
    out += buf;
    if (drift_px) {
      std::snprintf(
          buf, sizeof buf,
          "  without visual correction: max %.3f px, RMS %.3f px, final %.3f px (drift)\n",
          drift_px->max, drift_px->rms, drift_px->final);
      out += buf;
    }
  }
  std::snprintf(
      buf, sizeof buf,
      "  model error at the start %.1f mm; damping max %.4f; %ld frames; %.2f s simulated "
      "in %.2f s\n",
      model_error_mm, max_damping, frames, sim_time, wall_seconds);
  out += buf;
  if (world == ServoWorld::kPhysics) {
    std::snprintf(buf, sizeof buf,
                  "  vision: marker extraction max %.3f px, RMS %.3f px; render %.1f ms, marker "
                  "extraction %.2f ms per frame\n",
                  extraction_max_px, extraction_rms_px, render_ms, extract_ms);
    out += buf;
    if (law != ServoLawKind::kVisionForce) {
      std::snprintf(buf, sizeof buf, "  edge: true image ends %.3f px from the extracted line\n",
                    edge_error_px);
      out += buf;
    }
  }
  return out;
}

std::string ServoReport::json() const {
  using nlohmann::json;
  auto stats = [](const ErrorStats& s) {
    return json{{"max", s.max}, {"rms", s.rms}, {"final", s.final}};
  };
  json j{{"format", "viscon-servo/1"},
         {"task", task},
         {"law", std::string(toString(law))},
         {"world", std::string(toString(world))},
         {"outcome", std::string(toString(outcome))},
         {"message", message},
         {"status", std::string(toString(status))},
         {"image_error_px", stats(image_px)},
         {"travel_m", travel},
         {"max_damping", max_damping},
         {"frames", frames},
         {"sim_time_s", sim_time},
         {"wall_time_s", wall_seconds},
         {"model_error_mm", model_error_mm}};
  if (drift_px) j["drift_px"] = stats(*drift_px);
  if (world == ServoWorld::kPhysics)
    j["vision"] = {{"marker_max_px", extraction_max_px},
                   {"marker_rms_px", extraction_rms_px},
                   {"edge_px", edge_error_px},
                   {"render_ms", render_ms},
                   {"extract_ms", extract_ms}};
  if (law == ServoLawKind::kGuardedStop) j["stop_error_mm"] = stop_error_mm;
  if (law == ServoLawKind::kVisionForce)
    j["convergence"] = {{"starts", starts},
                        {"converged", converged},
                        {"away", away},
                        {"worst_miss_mm", worst_miss_mm},
                        {"final_force_n", final_force}};
  return j.dump(2) + "\n";
}

}  // namespace viscon
