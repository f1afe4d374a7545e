// Internal: goal-driven vision + force (paper §5) in the model world — control/'s
// PlanarVisionForceLaw integrated exactly: keep the contact and slide along the contact
// edges in the law's sense toward the goal's image until the sensed image error of P̂
// vanishes (the motion stops: the stick predicate fires).
#pragma once

#include <vector>

#include "image_model.h"
#include "viscon/sim/model_world.h"

namespace viscon::sim_detail {

/// How one run of the servo ended.
struct ServoOutcome {
  enum Kind {
    kStopped,       ///< the sensed image error vanished (or sliding stuck): stick fired
    kNotInContact,  ///< it started in free space: there is no contact to keep
    kLostContact,   ///< the chain of contact edges turned convex: contact would be lost
    kOutOfView,     ///< P̂ left the field of view
    kBounds,        ///< it slid onto the workspace bounds
  };
  Kind kind = kStopped;
  Vec2 point = Vec2::Zero();
  Contact contact;
  std::vector<Vec2> path;  ///< with recording: every corner and the end
};

/// The servo from `start` on contact `contact` (a previous run's Outcome) toward the
/// configuration `target`: the image of P̂ is measured with error `eta_px` pixels, so it
/// stops where the true image is the target's minus that error, on the chain of edges
/// joined by concave corners. The force controller commands the edge's tangent tilted into
/// the edge by `tilt` radians (a control error): with Coulomb friction μ it sticks where it
/// starts when the tilt reaches 90° − atan μ (PlanarVisionForceLaw::sticksAtOnce).
ServoOutcome runVisionForce(const ModelWorld& world, const ImageModel& image, const Vec2& target,
                            const Vec2& start, const Contact& contact, double eta_px, double tilt,
                            double friction, bool record);

}  // namespace viscon::sim_detail
