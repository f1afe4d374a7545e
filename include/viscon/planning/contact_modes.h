// Contact modes of the generalized damper on one contact edge (DESIGN §6).
#pragma once

#include "viscon/geometry/cspace.h"
#include "viscon/planning/motion.h"

namespace viscon {

/// What the velocities of a control cone can do on a contact edge with free-space normal
/// n and tangent t (BoundaryEdge conventions). Each flag says whether SOME velocity
/// direction in the (closed) cone does it; φ = atan μ.
///   contact:          d·n < 0 (d pushes into the edge; the robot touches it and stays)
///   can_stick:        d·n < 0 and |d·t| ≤ μ (−d·n)      ⇔ |ψ| ≤ θ + φ
///   slides_forward:   d·n ≤ 0 and d·t > μ (−d·n)        (moves along +t)
///   slides_backward:  d·n ≤ 0 and −d·t > μ (−d·n)       (moves along −t)
///   can_leave:        d·n > 0                            ⇔ ψ + θ > 90° (one side)
/// Boundary cases count as possible (the classification errs on the side of more
/// behaviours, which keeps every backprojection conservative).
struct EdgeModes {
  bool contact = false;
  bool can_stick = false;
  bool slides_forward = false;
  bool slides_backward = false;
  bool can_leave = false;
};

/// The modes of the cone of `motion` on an edge with unit tangent `tangent` whose free
/// side is on the left (normal = rotateCcw90(tangent)).
EdgeModes edgeModes(const Vec2& tangent, const MotionModel& motion);
inline EdgeModes edgeModes(const BoundaryEdge& edge, const MotionModel& motion) {
  return edgeModes(edge.tangent, motion);
}

/// One word per edge for pictures and reports, from the goal's point of view: the mode
/// that decides the edge's fate when it is not itself a goal.
enum class ContactMode {
  kNoContact,     ///< no velocity in the cone pushes into the edge
  kStick,         ///< some velocity sticks
  kSlideForward,  ///< every contact slides along +t and none leaves
  kSlideBackward, ///< every contact slides along −t and none leaves
  kSlideEither,   ///< contact slides, in either direction, and none leaves
  kLeave,         ///< some trajectories leave the edge (and none sticks)
};
ContactMode summarize(const EdgeModes& modes);
const char* toString(ContactMode mode);

}  // namespace viscon
