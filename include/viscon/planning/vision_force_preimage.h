// Goal-driven vision + force (paper §5, Fig. 4): where the law converges on an edge goal.
#pragma once

#include <vector>

#include "viscon/planning/planner.h"

namespace viscon {

/// The contact-edge pieces from which the goal-driven vision + force law converges on the
/// goal: the goal and the boundary walked from it across straight runs and concave
/// corners (not past a convex corner), as far as the camera sees it and the image distance
/// to the goal keeps growing away from it. Throws InputError unless the problem has an
/// edge goal on a C-obstacle edge in the camera's view.
std::vector<Segment> visionForceConvergence(const PlanningProblem& problem);

/// The one-step preimage of an edge goal with and without goal-driven vision + force
/// (paper §5 and Fig. 4), for the commanded direction whose compliant (sticking)
/// preimage is largest.
///   without: the compliant move alone — its 2-D strong preimage and the contact-edge
///            pieces from which it succeeds;
///   with:    in addition, the contact-edge pieces from which the vision + force law
///            converges on the goal (kept in contact, driven along the surface to shrink
///            the image distance to the goal's image): the boundary walked from the goal
///            across straight runs and concave corners (not past a convex corner, where
///            contact would be lost), as far as the camera sees it and the image distance
///            to the goal keeps decreasing toward it; and the 2-D region from which one
///            guarded move ends in contact on those pieces.
struct VisionForcePreimage {
  Vec2 velocity = Vec2::Zero();  ///< the commanded direction used
  PolygonSet area_without, area_with;
  std::vector<Segment> edges_without, edges_with;
  double length_without = 0.0, length_with = 0.0;  ///< total lengths (overlaps counted once)
};
/// Throws InputError unless the scene has an edge goal and a camera.
VisionForcePreimage visionForcePreimage(const PlanningProblem& problem,
                                        const PlannerOptions& options = {});

}  // namespace viscon
