// Generated scenes of a sweep (`generate:` in docs/SWEEP_FORMAT.md): planning's random
// scenes (planning/random_scene.h) made into scene files with a start, a camera and features.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "sweep_spec.h"
#include "viscon/planning/random_scene.h"

namespace viscon::app {

namespace {

constexpr double kStartRadius = 0.1;  // of the cell, the scene's length scale

std::string xy(const Vec2& p) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g]", p.x(), p.y());
  return buf;
}

// Whether the start ball around `c` looks free: its centre and 16 points of its circle free
// and inside the bounds. The case's own check (the start ball exactly in free space) is
// the planner's; a ball that fails it makes the case `invalid`.
bool looksFree(const RandomScene& rs, const Vec2& c) {
  for (int i = 0; i <= 16; ++i) {
    const double a = 2.0 * M_PI * i / 16.0;
    const Vec2 p = i == 16 ? c : Vec2(c + kStartRadius * Vec2(std::cos(a), std::sin(a)));
    const Box& b = rs.bounds;
    if (p.x() <= b.lo().x() || p.x() >= b.hi().x() || p.y() <= b.lo().y() || p.y() >= b.hi().y())
      return false;
    if (!rs.cspace.isFree(p)) return false;
  }
  return true;
}

// The start: above the goal (against the commanded motion (0, -1)), the first place from
// half a cell up, straight above or a little to the side, where the ball fits; else the
// middle of the bounds (the case is then likely `invalid`).
Vec2 startAbove(const RandomScene& rs, const Vec2& mid) {
  for (double t = 0.5; mid.y() + t < rs.bounds.hi().y(); t += 0.05)
    for (double dx : {0.0, -0.25, 0.25, -0.5, 0.5, -1.0, 1.0})
      if (looksFree(rs, mid + Vec2(dx, t))) return mid + Vec2(dx, t);
  return 0.5 * (rs.bounds.lo() + rs.bounds.hi());
}

void writeCamera(std::ostringstream& y, const RandomScene& rs, const Segment& goal) {
  const Vec2 mid = 0.5 * (goal.a + goal.b);
  const Box& b = rs.bounds;
  const Vec2 centre(mid.x(), b.hi().y() + 0.5 * b.height());
  const double depth = centre.y() - mid.y(), focal = 0.05;
  // The field of view spans the bounds' width at the goal's depth, and a fifth more.
  y << "camera:\n  center: " << xy(centre) << "\n  look: [0, -1]\n  focal_length: " << focal
    << "\n  pixels: 1024\n  width: " << 1.2 * focal * b.width() / depth << "\n";
  y << "features:\n  - {name: A, point: " << xy(goal.a) << "}\n  - {name: B, point: " << xy(goal.b)
    << "}\n";
}

}  // namespace

std::string generatedSceneYaml(const SweepGenerator& g, std::size_t k) {
  const std::uint64_t seed = g.seed + k;
  RandomSceneOptions options;
  options.goal_min_facing = 0.7;  // a goal the motion straight down pushes into
  const RandomScene rs = generateScene(g.edges, seed, options);
  const Segment& goal = rs.goal.segments.front();
  std::ostringstream y;
  y.precision(17);
  y << "version: 1\nname: gen" << seed << "\nworld:\n  bounds: [" << rs.bounds.lo().x() << ", "
    << rs.bounds.lo().y() << ", " << rs.bounds.hi().x() << ", " << rs.bounds.hi().y()
    << "]\n  obstacles:\n";
  for (std::size_t i = 0; i < rs.obstacles.size(); ++i) {
    y << "    - {name: o" << i << ", polygon: [";
    for (std::size_t j = 0; j < rs.obstacles[i].size(); ++j)
      y << (j ? ", " : "") << xy(rs.obstacles[i].vertex(j));
    y << "]}\n";
  }
  y << "robot:\n  point: [0, 0]\n";
  if (g.camera) writeCamera(y, rs, goal);
  y << "uncertainty:\n  start: {center: " << xy(startAbove(rs, 0.5 * (goal.a + goal.b)))
    << ", radius: " << kStartRadius << "}\n  control_cone_deg: 5\n  position_sensing: 0.02\n"
    << "  force_normal_deg: 5\n  friction: 0.2\n  visual_px: 1\n";
  y << "goal:\n  edge: {from: " << xy(goal.a) << ", to: " << xy(goal.b) << "}\n";
  y << "planner:\n  sensing: [force, position" << (g.camera ? ", vision" : "")
    << "]\n  max_steps: 6\n";
  return y.str();
}

}  // namespace viscon::app
