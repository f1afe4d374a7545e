// A multi-step motion strategy (DESIGN §6, §8: the plan JSON viscon-plan/1).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "viscon/geometry/polygon_set.h"
#include "viscon/geometry/ray_shooting.h"
#include "viscon/planning/motion.h"
#include "viscon/scene/scene.h"

namespace viscon {

/// What the planner returns besides the plan (DESIGN §1: expected outcomes are statuses).
enum class PlanStatus {
  kFound,         ///< a plan whose first preimage contains the whole start ball
  kInfeasible,    ///< proven: no plan exists within the action set (the search closed)
  kStepLimit,     ///< none within planner.max_steps steps (nothing pruned below)
  kPruned,        ///< none found, but a beam or a cap cut the search: nothing is proven
  kTimeout,       ///< the time budget ran out
  kInvalidStart,  ///< the start ball is not in free space
  kInvalidGoal,   ///< the goal is not a C-obstacle edge segment or a free region
};
std::string_view toString(PlanStatus status);

/// One step: an action, its termination predicate, the terminal set it was proven to end
/// in (`expected`, the next step's goal) and its preimage.
struct PlanStep {
  enum class Action {
    kMove,          ///< guarded/compliant motion at the unit commanded `velocity`
    kAlongSurface,  ///< Type II: P̂ held on `surface`'s ray, moving toward/away from the camera
    /// Goal-driven vision + force (paper §5): keep the contact under force control and
    /// drive P̂'s image to the goal's image; the motion converges on the goal.
    kVisualCompliant,
  };
  Action action = Action::kMove;
  Vec2 velocity = Vec2(0, -1);     ///< kMove: unit commanded direction (configuration space)
  std::string surface;             ///< kAlongSurface: the feature whose surface is followed
  bool toward_camera = false;      ///< kAlongSurface

  StopOn stop = StopOn::kContact;  ///< termination predicate
  std::string stop_surface;        ///< StopOn::kCrossing: the watched surface's feature
  PolygonSet stop_region;          ///< StopOn::kRegion: the region that is watched
  Vec2 stop_normal = Vec2::Zero();  ///< StopOn::kContact: sensed-normal condition (0: any)
  double stop_normal_cone = 0.0;    ///< its half-angle, radians
  /// StopOn::kRelease: the most the robot may travel between losing contact and the
  /// predicate firing (configuration-space units); `expected_region` is the lift-off set
  /// widened by it along the cone's directions.
  double stop_travel = 0.0;

  std::vector<Segment> expected_segments;  ///< the terminal set: segments ...
  PolygonSet expected_region;              ///< ... or a region
  PolygonSet preimage;                     ///< 2-D preimage (kMove)
  /// 1-D preimage: on the surface (kAlongSurface), on the contact edges (kVisualCompliant)
  std::vector<Segment> preimage_segments;
  /// Area of the preimage (kMove) or its length (kAlongSurface, kVisualCompliant).
  double preimageSize() const;
};

struct Plan {
  PlanStatus status = PlanStatus::kInfeasible;
  std::string scene;                 ///< scene name
  std::vector<Sensing> sensing;      ///< what the plan may use
  std::vector<PlanStep> steps;       ///< in execution order
  double planning_ms = 0.0;
  std::string message;               ///< why, for statuses other than kFound
  std::size_t backprojections = 0;   ///< work done
  int levels = 0;                    ///< back-chaining levels explored
};

}  // namespace viscon
