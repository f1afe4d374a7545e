// A commanded motion under control uncertainty and Coulomb friction, the predicate that
// terminates it, and its goal: the inputs of a backprojection (DESIGN §6) and of the
// model world that executes one motion.
#pragma once

#include <vector>

#include "viscon/common/types.h"
#include "viscon/geometry/polygon_set.h"
#include "viscon/geometry/ray_shooting.h"

namespace viscon {

/// A guarded or compliant motion in the planar C-space of a translating robot.
///
/// The actual velocity direction at every instant is any unit vector within
/// `cone_half_angle` of `velocity` (the control uncertainty cone, paper §6 and LMT); it may
/// change arbitrarily over time. The robot moves as a generalized damper: in free space it
/// follows the actual velocity d; on a contact edge with free-space normal n and tangent
/// t it sticks when d points into the edge inside the friction cone
/// (|d·t| ≤ μ (−d·n)), slides along ±t when d points into the edge outside it, and leaves
/// the edge when d·n > 0. It jams at a concave corner it is pushed into and leaves an edge
/// past a convex corner.
struct MotionModel {
  Vec2 velocity = Vec2(0.0, -1.0);  ///< commanded direction v* (need not be unit length)
  double cone_half_angle = 0.0;     ///< θ in radians, 0 ≤ θ < π/2
  double friction = 0.0;            ///< Coulomb coefficient μ ≥ 0 (0: the paper's case)

  /// Throws InputError unless velocity is finite and non-zero, 0 ≤ θ < π/2, μ ≥ 0 finite.
  void validate() const;
  /// v* / |v*|.
  Vec2 unitVelocity() const;
};

/// The two boundary directions of the control cone, d_left = R(+θ) v̂*, d_right =
/// R(−θ) v̂*, each rotated outward by a few ulps so that the rounded cone contains the exact
/// one (conservative). The doubles are then exact rationals for every later exact test.
struct ConeDirections {
  Vec2 left = Vec2::UnitX();
  Vec2 right = Vec2::UnitX();
  Vec2 centre = Vec2::UnitX();  ///< v̂*
};
ConeDirections coneDirections(const MotionModel& motion);

/// Which predicate watches the motion: its termination set T (DESIGN §6).
enum class StopOn {
  kContact,   ///< the first contact with any C-obstacle edge (not the workspace bounds)
  kStick,     ///< the robot sticks (velocity zero, sensed by force)
  kCrossing,  ///< the robot meets one of the watched segments (visual constraint surfaces)
  kRegion,    ///< the robot enters the watched region (sensed position)
  /// Contact lost: the sensed contact force drops to zero after the robot has been in
  /// contact during this motion (it may start in contact). The robot leaves contact where
  /// the generalized damper takes it off the C-obstacle boundary: past a convex vertex, or
  /// where a velocity of the cone points away from the edge (lift-off).
  kRelease,
};

/// How far a physical robot may travel between losing contact and the release predicate
/// firing (its force filter's delay), as a fraction of the bounds' diagonal. The planner
/// widens a release step's terminal set by this distance along the cone's directions; the
/// physics executor's force filter must fire within it (docs/simulation.md). The model
/// world fires at the lift-off point itself.
inline constexpr double kReleaseTravelFraction = 0.005;

/// The termination predicate. A passable curve that no predicate watches does not stop the
/// motion. Whatever the predicate, touching the workspace bounds is a failure, and so is
/// sticking when the predicate does not watch sticking (the motion would never end).
struct Termination {
  StopOn on = StopOn::kContact;
  /// kCrossing: the watched segments. The goal's segments are watched too.
  std::vector<Segment> crossings;
  /// kRegion: the watched region (closed). The goal region is watched too.
  PolygonSet region;
  /// kContact with a sensed-normal condition (DESIGN §8 `contact_normal`): when `normal`
  /// is non-zero, only contacts whose sensed normal lies within `normal_cone` radians of
  /// `normal` end the motion; the force sensor reports a contact edge's normal (free side)
  /// with an error up to `normal_error` radians (δ). Other contacts are compliant. A
  /// contact whose normal may or may not be sensed inside the cone may end the motion or
  /// not, and both outcomes must succeed.
  Vec2 normal = Vec2::Zero();
  double normal_cone = 0.0;
  double normal_error = 0.0;
};

/// The goal G: where the motion's first termination must lie.
struct Goal {
  /// Closed segments: on C-obstacle edges (kContact, kStick, kRelease) or in free space
  /// (kCrossing).
  std::vector<Segment> segments;
  /// A closed region (kRegion).
  PolygonSet region;
  /// Single boundary points (vertices) in G, besides the `segments` (contact, stick,
  /// release goals).
  std::vector<Vec2> points;
  /// Boundary goals: whether the segments' end points belong to G. false: only their
  /// relative interiors (and the `points`) do — the planner's subgoals, whose pieces come
  /// from a backprojection whose end vertices may fail (a convex corner where the damper
  /// slides off); it lists the vertices that succeed in `points`.
  bool closed = true;
};

}  // namespace viscon
