// What a physics trial (physics_trial.cpp) shares with its executor (physics_executor.cpp):
// the prepared plan and the camera's image helpers. Private to the physics module.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "viscon/physics/physics_executor.h"
#include "viscon/sim/line_image.h"

namespace viscon::physics {

// An obstacle edge in configuration space (shifted by −P̂'s offset) with its outward unit
// normal: where the robot rests on it, its reference point lies the sphere's radius along n.
struct ContactEdge {
  Vec2 a, b, n;
};

struct PhysicsExecutor::Impl {
  Impl(const Scene& s, const Plan& p, const PhysicsOptions& o)
      : scene(s), plan(p), options(o), model(s, p, [&] {
          ExecutorOptions e;
          e.inflate = o.inflate;
          return e;
        }()) {}
  Scene scene;
  Plan plan;
  PhysicsOptions options;
  Executor model;
  std::optional<Camera2D> camera;
  std::vector<double> feature_px;  // predicted image of each feature (calibrated camera)
  RayShooter obstacles{{Segment{Vec2(1e30, 1e30), Vec2(2e30, 1e30)}}};  // the map's edges
  PlanarWorldOptions world;        // with the derived values
  double diagonal = 1.0;
  double slack = 0.0;
  int filter_window = 20;           // the force and speed filters' samples: 10 ms
  std::vector<int> release_window;  // per step: the release predicate's filter (samples)
  double pixel_ratio = 1.0;         // the world's image pixels per scene camera pixel
  std::vector<ContactEdge> contact_edges;  // for calibrating the position sensor on contacts
  std::vector<std::vector<Segment>> region_edges;  // per step: its stop region's boundary
};

namespace detail {

// How far the image is shifted from what a camera model known to 1 cm / 1° predicts: the
// offset s (pixels, |s| ≤ kMaxShift) that lays the most predicted obstacle vertices within
// 1.5 px of a measured edge (ties: the smallest |s|). Pose errors of that size move every
// image point by nearly the same amount, so s registers the model on the image before the
// features are looked for within their usual 3 px.
inline constexpr double kMaxShift = 60.0;
double imageShift(const LineReading& reading, const std::vector<double>& predicted);

// Where vision + force must bring P̂'s image: the interval of pixels [lo, hi] whose points
// on the goal segment `g` are in it for every camera pose the executor allows, and the
// pixel it servoes to (its middle). The executor's camera model, when calibrated (or with
// geometric images); else the poses within the model's error that fit the frame without
// the robot (imageRanges), and failing that, the measured image of the feature nearest to
// the goal plus the model's offset between the two, taken as exact.
struct GoalImage {
  double target = 0.0, lo = 0.0, hi = 0.0;
};
GoalImage goalImage(const PhysicsExecutor::Impl& m, const Camera2D& cam, const Segment& g,
                    const std::vector<double>& predicted_features, std::vector<double>& feature_px,
                    const std::function<const LineReading&()>& measure_features);

/// One trial of the executor's plan in `w` (PhysicsExecutor::runTrial).
TrialResult runTrial(const PhysicsExecutor::Impl& m, ExecutionWorld& w, std::uint64_t seed,
                     std::uint64_t trial, bool record, bool trace, const StepEndHook* on_step_end);

}  // namespace detail
}  // namespace viscon::physics
