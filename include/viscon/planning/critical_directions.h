// Critical commanded directions: the finite set of directions v* at which the combinatorial
// structure of a backprojection can change (DESIGN §6, back-chaining over "the finite
// critical directions of the scene plus a uniform set").
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "viscon/geometry/cspace.h"
#include "viscon/geometry/ray_shooting.h"

namespace viscon {

/// Which events criticalDirections() reports, and how it prunes the vertex–vertex ones.
struct CriticalDirectionOptions {
  /// Report the vertex–vertex events (a cone boundary parallel to the line through two
  /// vertices: a ray cast from one vertex passes through the other). There are O(V²) of
  /// them for V vertices; the two limits below prune them.
  bool vertex_pairs = true;
  /// Only pairs of vertices at most this far apart (scene length units, > 0). Infinity: all
  /// pairs. Finite: a uniform grid finds the pairs in O(V + pairs) on uniform scenes. Rays
  /// stop at their first hit, so on cluttered scenes distant pairs rarely matter.
  double max_pair_distance = std::numeric_limits<double>::infinity();
  /// At most this many pairs: the closest ones (ties broken by the vertices' (x, y) order).
  /// Applied after max_pair_distance; with an infinite distance every pair is still visited
  /// (O(V²) time, O(max_pairs) memory).
  std::size_t max_pairs = std::numeric_limits<std::size_t>::max();
  /// De-duplication: in increasing order, an angle within this many radians of the last
  /// angle kept is dropped, and so is a last angle within it of the first one across ±π.
  /// Radians, in [0, 1e-6].
  double merge_tolerance = 1e-12;

  /// True when every field is in range; otherwise false, with the problem in *why.
  bool isValid(std::string* why = nullptr) const;
};

/// The commanded directions v* = (cos α, sin α), as angles α in (−π, π], sorted
/// increasingly and de-duplicated, at which the structure of the strong backprojection
/// under control cone half-angle θ and friction μ can change. With φ = atan μ, the cone's
/// boundary directions d± = R(±θ) v*, and for each edge its unit tangent t and free-space
/// normal n (BoundaryEdge conventions):
///   1. d± ∥ t (either sense), 4 angles per edge: the cone starts or stops pushing into the
///      edge (d·n = 0, the contact threshold) or leaving it (the leave threshold
///      d± ⟂ n, which is the same condition);
///   2. d± = R(±φ)(−n), 4 angles per obstacle edge (2 when μ = 0): a cone boundary meets a
///      friction-cone boundary, where sticking and sliding start or stop (|ψ| = θ + φ and
///      ψ ∓ θ = ±φ in DESIGN §6);
///   3. d± ∥ q − p for vertices p ≠ q (either sense), 4 angles per pair: the reversed cone
///      ray from p passes through q (see CriticalDirectionOptions for pruning).
/// Edges of kind kBounds take part in events 1 and 3 only: touching the bounds is a failure
/// whatever the contact mode, so their friction cones do not matter. Goal segments count as
/// edges for event 1 and their end points as vertices for event 3. The vertices are the
/// distinct end points of `edges` and `goals`.
///
/// On each open interval between consecutive returned angles, the contact modes of every
/// edge (edgeModes() in contact_modes.h) are constant; these flags change only at events
/// 1 and 2. Cost: O(E log E) for E edges plus the pairs and their sort.
/// Throws InputError unless 0 ≤ θ < π/2 and μ ≥ 0 are finite and the options are valid.
std::vector<double> criticalDirections(std::span<const BoundaryEdge> edges,
                                       std::span<const Segment> goals, double cone_half_angle,
                                       double friction,
                                       const CriticalDirectionOptions& options = {});

/// `angle` wrapped into (−π, π].
double wrapAngle(double angle);

}  // namespace viscon
