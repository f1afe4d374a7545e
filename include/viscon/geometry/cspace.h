// The configuration space of a translating polygonal robot in a bounded planar workspace.
#pragma once

#include <optional>
#include <vector>

#include "viscon/geometry/minkowski.h"
#include "viscon/geometry/ray_shooting.h"

namespace viscon {

/// An edge of the free-space boundary, directed so that free space lies on its LEFT.
/// `normal` is the unit normal pointing into free space (rotateCcw90(tangent)), i.e. the
/// outward normal n of the C-obstacle or of the bounds' complement; `tangent` is the unit
/// direction a → b (DESIGN §6 uses n and t for contact modes). Computed from the rounded
/// double vertices.
struct BoundaryEdge {
  enum Kind { kObstacle, kBounds };
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
  Vec2 tangent = Vec2::UnitX();
  Vec2 normal = Vec2::UnitY();
  Kind kind = kObstacle;  ///< on the workspace bounds, or on a C-obstacle
};

/// The workspace (bounds, obstacles, robot shape) and its configuration space, built once.
/// Configurations are positions of the robot frame's origin (its reference point).
/// Construction: one Minkowski sum per obstacle (reduced convolution: at most m·k
/// convolution segments for m obstacle and k robot vertices, about m + k when both are
/// convex), then a divide-and-conquer union and one difference with the bounds
/// (bench/geometry_bench.cpp times it).
/// Exact queries (free(), isFree()) run on one thread at a time (see PolygonSet).
class CSpace {
 public:
  /// `bounds`: where the reference point must stay. `obstacles`: workspace obstacles.
  /// `robot`: the translating robot in its own frame; absent for a point robot.
  CSpace(const Box& bounds, std::vector<Polygon> obstacles, std::optional<Polygon> robot);

  const Box& bounds() const { return bounds_; }
  const std::vector<Polygon>& obstacles() const { return obstacles_; }
  const std::optional<Polygon>& robot() const { return robot_; }
  /// Union of all C-obstacles O_i ⊕ (−R), not clipped to the bounds.
  const PolygonSet& cObstacles() const { return cobstacles_; }
  /// Free configurations: bounds minus the C-obstacles (closed; contact is free).
  const PolygonSet& free() const { return free_; }
  /// Edges of the free space's boundary, free space on the left (see BoundaryEdge).
  const std::vector<BoundaryEdge>& boundaryEdges() const { return edges_; }
  /// Exact: is q a free configuration (in the closed free space)?
  bool isFree(const Vec2& q) const { return free_.contains(q); }
  /// First boundary edge hit by the ray q + t d, t > 0 (index into boundaryEdges()).
  /// From a point in free space the ray always hits (the bounds close the space).
  std::optional<RayHit> shoot(const Vec2& q, const Vec2& d) const { return shooter_.shoot(q, d); }

 private:
  Box bounds_;
  std::vector<Polygon> obstacles_;
  std::optional<Polygon> robot_;
  PolygonSet cobstacles_;
  PolygonSet free_;
  std::vector<BoundaryEdge> edges_;
  RayShooter shooter_;
};

}  // namespace viscon
