// The model world: exact, event-driven generalized-damper kinematics of a point in the
// planar C-space (DESIGN §7). It executes one motion (MotionModel + Termination + Goal)
// under a velocity policy and is the independent oracle for backprojections (DESIGN §6,
// "Oracles") and the executor's model world.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "viscon/geometry/cspace.h"
#include "viscon/planning/motion.h"
#include "viscon/sim/velocity_policy.h"

namespace viscon {

/// Where a point is with respect to the free-space boundary (ModelWorld::edges() indices).
struct Contact {
  int edge = -1;  ///< the edge touched; at a vertex the edge ending there; −1: free space
  int next = -1;  ///< at a vertex, the edge starting there (edges()[next].a is the vertex)
  bool free() const { return edge < 0; }
  bool atVertex() const { return next >= 0; }
};

/// What the generalized damper does, for one actual direction d, at a point of the
/// free-space boundary (ModelWorld::respond).
struct ContactResponse {
  enum Kind {
    kFree,   ///< moves with ẋ = d into free space (or along an edge with d·n = 0)
    kSlide,  ///< slides along `edge`
    kStick,  ///< ẋ = 0
  };
  Kind kind = kFree;
  int edge = -1;       ///< kSlide: the edge slid along
  int sense = 0;       ///< kSlide: +1 along the edge's tangent (toward b), −1 against it
  double speed = 1.0;  ///< |ẋ|: 1 (kFree), |d·t| − μ|d·n| > 0 (kSlide), 0 (kStick)
};

/// The free space of a CSpace prepared for fast exact-event simulation: its boundary edges
/// (free side on the left, BoundaryEdge conventions) with their vertex adjacency and corner
/// types, and a ray shooter over them. An immutable value, independent of the CSpace once
/// built; every query is const and thread-safe (no PolygonSet query after construction).
///
/// The world works on the rounded double boundary edges of the CSpace (the same edges its
/// RayShooter uses). Point location is decided exactly for those edges, so it may differ
/// from CSpace::isFree (exact set) within one rounding of a vertex.
class ModelWorld {
 public:
  explicit ModelWorld(const CSpace& cspace);

  const Box& bounds() const { return bounds_; }
  const std::vector<BoundaryEdge>& edges() const { return edges_; }
  /// |b − a| of edge e.
  double edgeLength(int e) const { return length_[static_cast<std::size_t>(e)]; }
  /// The edge starting where edge e ends (at a pinch vertex: the one bounding the same free
  /// wedge), and the edge ending where e starts.
  int nextEdge(int e) const { return next_[static_cast<std::size_t>(e)]; }
  int previousEdge(int e) const { return prev_[static_cast<std::size_t>(e)]; }
  /// Turn at the vertex where edge e ends, exact: +1 concave (free space turns left, the
  /// free wedge is < 180°; the point can jam), −1 convex (obstacle corner, free wedge >
  /// 180°), 0 straight.
  int cornerTurn(int e) const { return turn_[static_cast<std::size_t>(e)]; }
  /// Length tolerance 1e-9 × the diagonal of the bounds: goal membership and watched-set
  /// touching are decided within it.
  double tolerance() const { return tolerance_; }
  double diagonal() const { return diagonal_; }

  /// Exact location of q in the closed free space bounded by edges(); O(edges).
  Containment locate(const Vec2& q) const;
  /// The edge or vertex on which q lies exactly (free when none); O(edges).
  Contact contactAt(const Vec2& q) const;
  /// Does the contact touch a kBounds edge?
  bool touchesBounds(const Contact& c) const;
  /// Does the contact touch a kObstacle edge?
  bool touchesObstacle(const Contact& c) const;
  /// What pushing into the contact means: −n of its edge, at a vertex −(n_A + n_B)
  /// normalized (−n_A where they cancel); zero in free space.
  Vec2 inwardNormal(const Contact& c) const;

  /// The first boundary point met by the free flight q + t d, t > 0.
  struct Hit {
    Contact contact;            ///< the vertex when the ray passes exactly through an end point
    Vec2 point = Vec2::Zero();  ///< on the edge (projected) or exactly the vertex
    double along = 0.0;         ///< arc length from edges()[contact.edge].a (interior only)
    double t = 0.0;             ///< ray parameter in units of |d|
  };
  /// Ray shooting (exact hit decisions, RayShooter). `leaving` is the contact q lies on, if
  /// any: a ray leaving an edge interior ignores its own (rounded) edge. At a vertex the
  /// returned pair is the free wedge the ray arrives in. nullopt when nothing is hit (the ray
  /// escaped the bounds, which only rounding can cause).
  std::optional<Hit> shoot(const Vec2& q, const Vec2& d, const Contact& leaving = {}) const;

  /// The generalized damper at contact `where` for unit direction d and friction μ.
  /// On an edge interior (normal n, tangent t): d·n ≥ 0 → kFree; |d·t| ≤ μ(−d·n) → kStick;
  /// else kSlide along sign(d·t) t at speed |d·t| − μ|d·n|.
  /// At a vertex between edge A (ending there) and B (starting there) — the complementarity
  /// solution of ẋ = d + λ_A n_A + λ_B n_B + friction, λ ≥ 0, ẋ·n ≥ 0, λ (ẋ·n) = 0 with
  /// Coulomb friction on the one active edge:
  ///   1. kFree if d lies in the closed free cone at the vertex: d·n_A ≥ 0 and d·n_B ≥ 0 at a
  ///      concave (or straight) vertex, d·n_A ≥ 0 or d·n_B ≥ 0 at a convex one (so past a
  ///      convex corner the point leaves with d when d no longer pushes into the next edge);
  ///   2. kSlide on B along +t_B if d·n_B < 0 and d·t_B > μ(−d·n_B), or on A along −t_A if
  ///      d·n_A < 0 and −d·t_A > μ(−d·n_A) (moving along one edge separates from the other;
  ///      at a concave vertex at most one holds; at a convex vertex, where both can, the faster
  ///      slide wins, B on a tie);
  ///   3. kStick otherwise: a concave vertex jams when d pushes into it (e.g. d·n_A < 0 and
  ///      d·n_B < 0 while sliding in along A), a convex one when d lies in B's friction cone.
  /// Precondition: `where` is a contact of this world; unit d.
  ContactResponse respond(const Contact& where, const Vec2& d, double friction) const;

 private:
  Box bounds_;
  std::vector<BoundaryEdge> edges_;
  std::vector<double> length_;
  std::vector<int> next_, prev_, turn_;
  std::vector<char> pinch_;  // several edges start where edge e ends
  RayShooter shooter_;
  double diagonal_ = 1.0;
  double tolerance_ = 1e-9;
};

/// Why a run stopped.
enum class RunStatus {
  kGoal,          ///< the predicate fired at a point of the goal: success
  kOutsideGoal,   ///< the predicate fired outside the goal
  kBounds,        ///< touched a kBounds edge (or left the bounds)
  kStuck,         ///< stuck (predicate not kStick) and no switch can free it
  kBudget,        ///< RunOptions::max_events or max_time exceeded (safety cap)
  kInvalidStart,  ///< the start is not in the closed free space (or not finite)
};
const char* toString(RunStatus status);

/// Caps and recording for one run.
struct RunOptions {
  /// Safety cap on events plus switches (Outcome::events + Outcome::switches). While the
  /// direction d is constant, x·d strictly increases along every motion that does not stick
  /// (free flight ẋ·d = 1, sliding ẋ·d = (|d·t| − μ|d·n|)|d·t|), so each constant piece of a
  /// policy has finitely many contact events; the cap triggers only for a policy that
  /// switches very often before termination (a random policy stuck or crawling on an edge
  /// where most of the cone sticks can take thousands of switches), or a bug. Note that
  /// s = x·v̂* itself may decrease while sliding on an edge where sticking is possible.
  std::size_t max_events = 100000;
  /// Cap on simulated time (unit speed in free space: time = free path length).
  double max_time = std::numeric_limits<double>::infinity();
  /// Keep the polyline of positions in Outcome::path (off: no heap allocation per run).
  bool record_path = false;

  bool isValid(std::string* why = nullptr) const;
};

/// The outcome of one run.
struct Outcome {
  RunStatus status = RunStatus::kInvalidStart;
  Vec2 point = Vec2::Zero();  ///< where it stopped (termination point, or where it failed)
  double time = 0.0;          ///< when it stopped
  std::size_t events = 0;     ///< contact events: boundary hits, corners, watched set, lift-off
  std::size_t switches = 0;   ///< policy switches processed (kSwitch decisions)
  int decisions = 0;          ///< policy decisions (choose() calls)
  Contact contact;            ///< boundary contact at `point`
  std::vector<Vec2> path;     ///< positions at every event (RunOptions::record_path)

  bool success() const { return status == RunStatus::kGoal; }
  /// One line: status, point, time, events, switches.
  std::string briefReport() const;
};

/// The force sensor of a kContact motion with a sensed-normal condition
/// (Termination::normal ≠ 0): at every contact event the world asks it which contact
/// normal it senses, and the motion ends iff that direction lies within
/// Termination::normal_cone of Termination::normal. A sensor must be deterministic given the
/// sequence of calls since reset(), so that runs repeat.
class NormalSensor {
 public:
  virtual ~NormalSensor() = default;
  /// Starts a new run.
  virtual void reset() {}
  /// The sensed unit normal when the true contact normal lies in the cone spanned by the
  /// unit free-side normals `a` and `b`: a == b on an edge interior; at a vertex the normals
  /// of its two obstacle edges (the reaction of a vertex contact may be any non-negative
  /// combination of them).
  virtual Vec2 sense(const Vec2& a, const Vec2& b) = 0;
};

/// What a run is told besides its start and policy.
struct RunContext {
  /// The contact the start lies on, when the start is where a previous run in the same world
  /// stopped (its Outcome::point and Outcome::contact): such a point is computed on a
  /// rounded edge and need not lie on it exactly, so it is not located again. nullopt: the
  /// start is located exactly.
  std::optional<Contact> contact;
  /// The force sensor for a sensed-normal condition; nullptr: exact sensing, where a contact
  /// fires when the normal of its edge (at a vertex: of either obstacle edge) is in the cone.
  NormalSensor* normal_sensor = nullptr;
};

/// One motion (MotionModel, Termination, Goal) prepared for many runs in one world.
///
/// Semantics of a run (the contract the backprojection is tested against):
/// - the actual direction is d = R(s θ) v̂* with s from the policy; the damper is
///   ModelWorld::respond; motion is piecewise linear between events (exact event times).
/// - termination, the first event wins: kContact at the first touching of a kObstacle edge
///   (with a sensed-normal condition: at the first contact event — arriving on an edge or at
///   a vertex, sliding from a vertex onto an edge, or the start — whose sensed normal is in
///   the condition's cone, RunContext::normal_sensor; other contacts are compliant);
///   kStick at the first stick; kCrossing at the first point of the path within tolerance of a
///   watched segment (termination.crossings and goal.segments; touching counts); kRegion at
///   the first point in termination.region ∪ goal.region (closed, within tolerance). A start
///   already on the watched set (or, for kContact, on an obstacle edge) terminates at t = 0.
///   kRelease at the first instant the damper's response at an obstacle contact is free
///   (ModelWorld::respond gives kFree: past a convex vertex, out of a concave one, or where
///   the direction stops pushing into the edge), once the point has touched an obstacle in
///   this motion (a start on an obstacle edge counts, so such a start whose first direction
///   points away terminates at t = 0); it terminates at that lift-off point, on the boundary,
///   with Outcome::contact the contact it leaves. A motion that never touches an obstacle
///   does not release.
/// - success iff the termination point is within tolerance of a goal segment (kContact,
///   kStick, kCrossing, kRelease), of a goal point (kRelease), or in the closed goal.region
///   (kRegion, within tolerance).
/// - failure: kBounds when the point touches a kBounds edge; kStuck when it sticks under
///   another predicate and the policy schedules no further switch, or no direction in the
///   cone can move it from where it is; kBudget; kInvalidStart.
/// - several events at one instant are taken in this order: the predicate (contact,
///   crossing, region, release), then the bounds, then sticking.
/// The world must outlive the task. Thread-safe: runs may proceed in parallel, each with
/// its own policy. A run that records no path allocates nothing itself; only the exact
/// (rational) fall-back of the geometry predicates may, on degenerate input such as a ray
/// leaving exactly from a vertex. Cost: a few microseconds per run on scenes of ~50 edges.
class MotionTask {
 public:
  /// Throws InputError on an invalid motion, a goal or watched segment of zero length, or a
  /// goal point that is not finite.
  /// Cost: for kRegion one union of the two regions (exact); otherwise O(edges × segments).
  MotionTask(const ModelWorld& world, const MotionModel& motion, const Termination& termination,
             const Goal& goal);

  /// Runs the motion from `start` under `policy` (which is reset() first, as is the
  /// context's sensor).
  Outcome run(const Vec2& start, VelocityPolicy& policy, const RunOptions& options = {},
              const RunContext& context = {}) const;

  /// The same motion with its watched set translated by `shift` (kCrossing: the watched and
  /// goal segments; kRegion: the watched region, termination.region ∪ goal.region); the goal
  /// that inGoal() tests is unchanged. This is a sensed-position predicate with a constant
  /// sensing error e: "x + e ∈ Q" is "x ∈ Q − e", shift = −e. No exact geometry; cost
  /// O(edges × watched segments), for one run per shift in Monte Carlo.
  MotionTask shiftedWatch(const Vec2& shift) const;

  /// d = R(s θ) v̂* for a cone coordinate s ∈ [−1, 1].
  Vec2 direction(double s) const;
  /// Is p in the goal (the success test above)?
  bool inGoal(const Vec2& p) const;
  const ModelWorld& world() const { return *world_; }
  const MotionModel& motion() const { return motion_; }
  StopOn stopOn() const { return on_; }

  struct Data;  // prepared watched and goal sets (implementation only)

 private:
  MotionTask(const ModelWorld& world, const MotionModel& motion, StopOn on,
             std::shared_ptr<const Data> data)
      : world_(&world), motion_(motion), on_(on), data_(std::move(data)) {}
  const ModelWorld* world_;
  MotionModel motion_;
  StopOn on_;
  std::shared_ptr<const Data> data_;
};

/// One run without keeping the preparation: MotionTask(world, …).run(start, policy, options).
Outcome simulate(const ModelWorld& world, const Vec2& start, const MotionModel& motion,
                 const Termination& termination, const Goal& goal, VelocityPolicy& policy,
                 const RunOptions& options = {});

}  // namespace viscon
