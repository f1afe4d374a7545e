// Small scenes and helpers shared by the sim tests.
#pragma once

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "viscon/geometry/cspace.h"
#include "viscon/planning/motion.h"
#include "viscon/sim/model_world.h"

namespace viscon::sim_test {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Point robot among `obstacles` in `bounds`.
inline CSpace pointSpace(const Box& bounds, std::vector<Polygon> obstacles) {
  return CSpace(bounds, std::move(obstacles), std::nullopt);
}

inline MotionModel motionOf(const Vec2& velocity, double theta, double friction = 0.0) {
  MotionModel m;
  m.velocity = velocity;
  m.cone_half_angle = theta;
  m.friction = friction;
  return m;
}

inline Termination stopOn(StopOn on) {
  Termination t;
  t.on = on;
  return t;
}

inline Goal goalSegments(std::vector<Segment> segments) {
  Goal g;
  g.segments = std::move(segments);
  return g;
}

/// Index of the boundary edge from a to b (exact end points), or −1.
inline int edgeFromTo(const std::vector<BoundaryEdge>& edges, const Vec2& a, const Vec2& b) {
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (edges[i].a == a && edges[i].b == b) return static_cast<int>(i);
  return -1;
}

// A block [2, 8] × [1, 3] in [0, 10]²: its top runs from (2, 3) to the convex corner (8, 3),
// its right side from (8, 3) down to (8, 1).
struct BlockScene {
  CSpace cs = pointSpace(Box({0, 0}, {10, 10}), {Polygon::rectangle(Box({2, 1}, {8, 3}))});
  ModelWorld world{cs};
  int top = edgeFromTo(world.edges(), Vec2(2, 3), Vec2(8, 3));
  int right = edgeFromTo(world.edges(), Vec2(8, 3), Vec2(8, 1));
};

}  // namespace viscon::sim_test
