// Strong and weak backprojections B(G, v*, θ, μ, T) in the planar C-space (DESIGN §6).
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <span>
#include <vector>

#include "viscon/geometry/cspace.h"
#include "viscon/planning/contact_modes.h"
#include "viscon/planning/motion.h"

namespace viscon {

/// A zone where a predicate may fire early (the resolution band of a visual surface):
/// whatever enters `zone` must be inside `allowed` there, or the step could end outside
/// its next preimage.
struct EarlyFiringZone {
  PolygonSet zone;
  PolygonSet allowed;
};

struct BackprojectionOptions {
  /// Compute the weak backprojection too (some trajectory reaches G).
  bool weak = true;
  /// Zones where the predicate may fire before it is certain to (see EarlyFiringZone).
  std::vector<EarlyFiringZone> early_firing;
  /// Build the arrangement with the plain exact sweep (SubdivisionMode::kReference)
  /// instead of the filtered one: the same result, slower; for cross-checks and benchmarks.
  bool reference_arrangement = false;
  /// When > 0 (length units), `strong` leaves out the points within this distance of the
  /// cells of its closure that do not succeed — the workspace bounds, watched pieces
  /// outside G, contact pieces and vertices from which some motion fails — so that every
  /// point of the closed set reported succeeds (the union of the good faces alone has such
  /// cells on its boundary). 0: `strong` is the closure of the good faces.
  double closure_margin = 0.0;
  /// With closure_margin > 0: leave `strong` the closure of the good faces and return the
  /// polygons that the margin takes out of it in `closure_cuts` instead, for a caller that
  /// needs the cut set of only some backprojections (withoutClosureCuts applies them).
  bool defer_closure_cut = false;
  /// Stop with BackprojectionCancelled once this time has passed (checked inside both
  /// arrangements' sweeps, every 256 events, and between the construction's phases).
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

/// Thrown by backproject() when its deadline has passed.
struct BackprojectionCancelled : std::runtime_error {
  BackprojectionCancelled() : std::runtime_error("backprojection: the deadline passed") {}
};

/// A piece of the free-space boundary with its contact modes, for pictures and tests.
struct BoundaryPiece {
  Segment segment;          ///< free space on the left
  EdgeModes modes;
  ContactMode mode = ContactMode::kNoContact;
  bool goal = false;        ///< part of the goal
  bool good = false;        ///< every motion from it reaches G (part of the strong set's closure)
};

struct BackprojectionStats {
  std::size_t rays = 0;      ///< rays cast from vertices
  std::size_t faces = 0;     ///< free faces of the arrangement
  std::size_t edges = 0;     ///< arrangement edges
  std::size_t vertices = 0;  ///< arrangement vertices
  bool rays_inserted = false;  ///< rays inserted into the first arrangement (no second sweep)
  double milliseconds = 0.0;
};

struct Backprojection {
  /// Strong: every trajectory consistent with the motion reaches G and terminates there
  /// (the closure of the good faces, or less by options.closure_margin).
  PolygonSet strong;
  /// Weak: some trajectory does (empty unless options.weak).
  PolygonSet weak;
  /// Free-space boundary pieces (edges of C-obstacles and bounds, cut at arrangement
  /// vertices) with their modes, in lexicographic order of their end points.
  std::vector<BoundaryPiece> boundary;
  /// Vertices of the arrangement on C-obstacle edges (not the bounds) from which every
  /// motion reaches G: where a previous step may end in contact at a single point
  /// (lexicographic order).
  std::vector<Vec2> good_vertices;
  /// With options.defer_closure_cut: what closure_margin takes out of `strong`.
  std::vector<Polygon> closure_cuts;
  BackprojectionStats stats;
};

/// `closure` less the union of `cuts` (a deferred closure cut, Backprojection::closure_cuts).
PolygonSet withoutClosureCuts(const PolygonSet& closure, std::span<const Polygon> cuts);

/// The part of a backprojection that does not depend on the commanded direction: the goal
/// validated, and the first arrangement (the free-space boundary, the goal and watched
/// sets, the early-firing zones). Built once per subgoal, it backprojects every candidate
/// direction with the same result as backproject() and without redoing that work. Keeps a
/// reference to `cspace`, which must outlive it; copies the rest. Throws as backproject().
class BackprojectionSetup {
 public:
  BackprojectionSetup(const CSpace& cspace, const Termination& termination, const Goal& goal,
                      const BackprojectionOptions& options = {});
  /// backproject(cspace, motion, termination, goal, options).
  Backprojection backproject(const MotionModel& motion) const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

/// The strong (and weak) backprojection of `goal` under `motion`, terminated by
/// `termination`, in `cspace`. Exact arrangement (CGAL Epeck) of the free-space boundary,
/// the goal and watched sets, and the two reversed cone rays from every vertex, each cut
/// at its first hit; its faces are classified by a linear-time fixed point over the
/// "can move next into" relation (s = x·v* increases along every non-sticking motion).
/// Throws InputError on an invalid motion or a goal segment of zero length.
Backprojection backproject(const CSpace& cspace, const MotionModel& motion,
                           const Termination& termination, const Goal& goal,
                           const BackprojectionOptions& options = {});

}  // namespace viscon
