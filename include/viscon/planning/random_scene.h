// Random planar scenes for tests and benchmarks of the planner: workspace bounds, simple
// polygonal obstacles, the C-space of a point robot and a goal segment on an obstacle edge
// that a given commanded motion pushes into.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "viscon/common/types.h"
#include "viscon/geometry/box.h"
#include "viscon/geometry/cspace.h"
#include "viscon/geometry/polygon.h"
#include "viscon/planning/motion.h"

namespace viscon {

/// How generateScene() places and shapes obstacles. Lengths are in scene units.
struct RandomSceneOptions {
  /// The commanded direction v*: the goal lies on an obstacle edge with outward normal n
  /// such that n·v* < 0 (the motion pushes into it). Any non-zero finite vector.
  Vec2 velocity = Vec2(0.0, -1.0);
  /// false: obstacles are pairwise disjoint and at least `0.1 * cell` apart (one per cell of
  /// a jittered grid). true: centres uniform in the bounds, so obstacles may overlap.
  bool overlapping = false;
  /// Side of the square cell that holds one obstacle: the length scale of the scene (> 0).
  double cell = 1.0;
  /// Fraction of grid cells that hold an obstacle, in (0, 1]. The bounds hold
  /// ⌈m / occupancy⌉ cells for m obstacles, so their side grows like √n.
  double occupancy = 0.7;
  /// Circumradius of an obstacle, drawn uniformly from [min_radius, max_radius] · cell,
  /// with 0 < min_radius ≤ max_radius ≤ 0.45.
  double min_radius = 0.15;
  double max_radius = 0.4;
  /// Probability that an obstacle of 4 or more vertices is convex; the others have one
  /// reflex vertex at least. Triangles are always convex. In [0, 1].
  double convex_fraction = 0.5;
  /// The goal edge satisfies −n·v̂* > goal_min_facing, in [0, 1). If no edge on the
  /// free-space boundary qualifies, the one with the largest −n·v̂* is used.
  double goal_min_facing = 0.0;
  /// Length of the goal as a fraction of its edge, in (0, 1]; the goal is centred on the
  /// edge (rounded to a multiple of 2⁻¹⁰ of the edge, see RandomScene::goal).
  double goal_fraction = 0.5;

  /// True when every field is in range; otherwise false, with the first problem (naming the
  /// field and its expected range) in *why when why is not null.
  bool isValid(std::string* why = nullptr) const;
};

/// A generated scene. Obstacles are CCW simple polygons (valid viscon::Polygon input) with
/// 3 to 8 vertices, strictly inside the bounds; `cspace` is their C-space for a point
/// robot, `CSpace(bounds, obstacles, std::nullopt)`, so C-obstacles are the obstacles.
struct RandomScene {
  Box bounds;
  std::vector<Polygon> obstacles;
  CSpace cspace;
  /// One segment on the free-space boundary, on an obstacle edge that the commanded motion
  /// pushes into, directed like its BoundaryEdge (free space on the left). Vertices of the scene
  /// are multiples of a power of two (2⁻²⁰ of the cell, about), so the goal's end points, at dyadic
  /// fractions of the edge, lie exactly on it.
  Goal goal;
  /// Index into cspace.boundaryEdges() of the edge that holds the goal.
  std::size_t goal_edge = 0;
  /// Total number of obstacle edges (the sum of the obstacles' vertex counts).
  std::size_t edges = 0;
};

/// A random scene with exactly `edges` obstacle edges in total (edges ≥ 3), deterministic
/// for `seed`: the draws use std::mt19937_64 and viscon's own conversion to uniform reals,
/// so they do not depend on the standard library's distributions.
///
/// Obstacles: random vertex counts in [3, 8] summing to `edges`; each is a polygon around
/// a centre with vertices at increasing, jittered angles (star-shaped, hence simple):
/// convex when every vertex is on the circumcircle, non-convex with one vertex pulled
/// inside the chord of its neighbours. Clutter density is constant in n: about
/// `occupancy` obstacles per cell² whatever the number of edges.
/// Cost: O(n) for the obstacles plus one CSpace construction (O(n log n)).
/// Throws InputError if edges < 3 or the options are invalid (the message says which).
RandomScene generateScene(std::size_t edges, std::uint64_t seed,
                          const RandomSceneOptions& options = {});

}  // namespace viscon
