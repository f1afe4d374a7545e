// Independent oracles for the strong backprojection (DESIGN §6), by simulation in the
// event-driven model world (viscon::sim), which shares no code with the arrangement:
//   inside:  every trajectory from ≥ 10,000 points inside B (cone extremes, switching,
//            random piecewise-constant) reaches G and terminates there;
//   outside: from points farther than 2% of the scene size from B, the adversary finds a
//            failing trajectory for ≥ 99% of them;
//   grid:    on 20 generated scenes, B and the set of grid points from which the adversary
//            finds no failure agree by area (IoU over the grid points ≥ 0.98).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "viscon/planning/backprojection.h"
#include "viscon/planning/random_scene.h"
#include "viscon/sim/adversary.h"
#include "viscon/sim/model_world.h"
#include "viscon/sim/velocity_policy.h"

namespace viscon {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Problem {
  std::string name;
  CSpace cspace;
  MotionModel motion;
  Termination term;
  Goal goal;
};

Vec2 unitAt(double deg) { return Vec2(std::cos(deg * kDeg), std::sin(deg * kDeg)); }

Polygon blockWithHole(double w) {
  return Polygon({{-1, 0}, {1, 0}, {1, 1}, {w / 2, 1}, {w / 2, 0.5}, {-w / 2, 0.5},
                  {-w / 2, 1}, {-1, 1}});
}

// Hand-made problems: peg-in-hole (stick and first contact), a friction funnel and an
// oblique command into the hole.
std::vector<Problem> handProblems() {
  std::vector<Problem> out;
  const Box bounds(Vec2(-2, -0.5), Vec2(2, 3));
  {
    Problem p{"peg_stick", CSpace(bounds, {blockWithHole(0.2)}, std::nullopt), {}, {}, {}};
    p.motion.velocity = Vec2(0, -1);
    p.motion.cone_half_angle = 8 * kDeg;
    p.term.on = StopOn::kStick;
    p.goal.segments = {Segment{Vec2(-0.1, 0.5), Vec2(0.1, 0.5)}};
    out.push_back(std::move(p));
  }
  {
    Problem p{"peg_oblique_mu", CSpace(bounds, {blockWithHole(0.2)}, std::nullopt), {}, {}, {}};
    p.motion.velocity = unitAt(-70);
    p.motion.cone_half_angle = 10 * kDeg;
    p.motion.friction = 0.3;
    p.term.on = StopOn::kStick;
    p.goal.segments = {Segment{Vec2(-0.1, 0.5), Vec2(0.1, 0.5)}};
    out.push_back(std::move(p));
  }
  {
    Problem p{"peg_contact", CSpace(bounds, {blockWithHole(0.4)}, std::nullopt), {}, {}, {}};
    p.motion.velocity = unitAt(-80);
    p.motion.cone_half_angle = 15 * kDeg;
    p.term.on = StopOn::kContact;
    p.goal.segments = {Segment{Vec2(-0.2, 0.5), Vec2(0.2, 0.5)}};
    out.push_back(std::move(p));
  }
  {
    const Polygon funnel({{-2, 0}, {2, 0}, {2, 2}, {0.2, 0.5}, {-0.2, 0.5}, {-2, 2}});
    Problem p{"funnel_mu", CSpace(Box(Vec2(-3, -1), Vec2(3, 4)), {funnel}, std::nullopt), {}, {}, {}};
    p.motion.velocity = unitAt(-95);
    p.motion.cone_half_angle = 6 * kDeg;
    p.motion.friction = 0.3;
    p.term.on = StopOn::kStick;
    p.goal.segments = {Segment{Vec2(-0.2, 0.5), Vec2(0.2, 0.5)}};
    out.push_back(std::move(p));
  }
  return out;
}

// Generated scenes: random obstacles, random v*, θ in [2°, 30°], μ in {0, 0.3}, the goal on
// an edge facing v*. Every other scene with μ = 0.3 uses the sticking predicate, with v*
// within θ of the goal edge's inward normal and θ < 15° < φ = atan 0.3, so that the goal
// sticks (a goal piece that can slide off its ends onto a sticking edge has an empty strong
// backprojection: with μ = 0 every partial goal does); the others first contact.
// A scene whose backprojection is smaller than 0.1% of its bounds' area carries no
// information for an area comparison and is redrawn (the count of redraws is reported).
std::vector<Problem> generatedProblems(int count) {
  std::vector<Problem> out;
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), cone(2.0, 30.0), u11(-1.0, 1.0);
  int redrawn = 0;
  for (std::uint64_t seed = 1000; static_cast<int>(out.size()) < count; ++seed) {
    double theta = cone(rng) * kDeg;
    const int i = static_cast<int>(out.size());
    const bool stick = i % 4 == 1;
    if (stick) theta = 2.0 * kDeg + (theta - 2.0 * kDeg) * 13.0 / 28.0;  // [2°, 15°]
    RandomSceneOptions o;
    o.velocity = unitAt(angle(rng));
    o.goal_min_facing = 0.5;
    o.goal_fraction = 0.8;
    RandomScene rs = generateScene(24, seed, o);
    Problem p{"generated_" + std::to_string(i), rs.cspace, {}, {}, rs.goal};
    Vec2 v = o.velocity;
    if (stick) {
      const BoundaryEdge& e = rs.cspace.boundaryEdges()[rs.goal_edge];
      const double a = 0.9 * theta * u11(rng);
      const Vec2 m = -e.normal;
      v = Vec2(std::cos(a) * m.x() - std::sin(a) * m.y(), std::sin(a) * m.x() + std::cos(a) * m.y());
    }
    p.motion.velocity = v;
    p.motion.cone_half_angle = theta;
    p.motion.friction = (i % 2) ? 0.3 : 0.0;
    p.term.on = stick ? StopOn::kStick : StopOn::kContact;
    BackprojectionOptions strong_only;
    strong_only.weak = false;
    const Backprojection b = backproject(p.cspace, p.motion, p.term, p.goal, strong_only);
    if (b.strong.area() < 0.001 * p.cspace.bounds().area()) {
      if (++redrawn > 20 * count) ADD_FAILURE() << "too many scenes with a negligible backprojection";
      if (redrawn > 20 * count) break;
      continue;
    }
    out.push_back(std::move(p));
  }
  std::printf("generated %d scenes (%d redrawn for a negligible backprojection)\n", count, redrawn);
  return out;
}

// Fast point location in the set's pieces rounded to doubles (the exact set is within an
// ulp of them; sample points that close to the boundary have probability ~1e-16).
struct Pieces {
  explicit Pieces(const PolygonSet& set) : pieces(set.polygons()) {}
  bool inside(const Vec2& p) const {
    for (const PolygonWithHoles& x : pieces)
      if (x.locate(p) == Containment::kInside) return true;
    return false;
  }
  std::vector<PolygonWithHoles> pieces;
};

// Uniform points inside `set` (rejection from its bounding box).
std::vector<Vec2> samplesInside(const PolygonSet& set, std::size_t n, std::mt19937_64& rng) {
  const Box box = set.boundingBox();
  const Pieces pieces(set);
  std::uniform_real_distribution<double> ux(box.lo().x(), box.hi().x()), uy(box.lo().y(), box.hi().y());
  std::vector<Vec2> out;
  std::size_t tries = 0;
  while (out.size() < n && tries < 200 * n) {
    ++tries;
    const Vec2 p(ux(rng), uy(rng));
    if (pieces.inside(p)) out.push_back(p);
  }
  return out;
}


std::vector<Problem> allProblems() {
  std::vector<Problem> p = handProblems();
  std::vector<Problem> g = generatedProblems(4);
  for (Problem& x : g) p.push_back(std::move(x));
  return p;
}

TEST(BackprojectionOracle, InsideEveryTrajectorySucceedsOutsideTheAdversaryFails) {
  std::mt19937_64 rng(7);
  for (const Problem& pr : allProblems()) {
    SCOPED_TRACE(pr.name);
    const Backprojection b = backproject(pr.cspace, pr.motion, pr.term, pr.goal);
    ASSERT_FALSE(b.strong.empty());
    const ModelWorld world(pr.cspace);
    const MotionTask task(world, pr.motion, pr.term, pr.goal);

    // Inside: ≥ 10,000 points, each under several policies.
    const std::vector<Vec2> inside = samplesInside(b.strong, 10000, rng);
    ASSERT_EQ(inside.size(), 10000u);
    std::size_t failures = 0, runs = 0;
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double diag = world.diagonal();
    for (std::size_t k = 0; k < inside.size(); ++k) {
      const Vec2& p = inside[k];
      ConstantPolicy left(1.0), right(-1.0), centre(0.0);
      const double t1 = u01(rng) * 0.3 * diag;
      SwitchingPolicy lr(1.0, -1.0, {t1}), rl(-1.0, 1.0, {t1, 2.0 * t1});
      RandomPolicy random(rng(), 0.05 * diag);
      for (VelocityPolicy* pol : std::initializer_list<VelocityPolicy*>{&left, &right, &centre, &lr, &rl, &random}) {
        const Outcome o = task.run(p, *pol);
        ++runs;
        if (!o.success()) {
          if (++failures <= 3)
            ADD_FAILURE() << "from " << p.transpose() << " policy " << pol->describe() << ": "
                          << o.briefReport();
        }
      }
      // The full adversary on every 20th point.
      if (k % 20 == 0) {
        AdversaryOptions ao;
        ao.random_policies = 8;
        const auto cex = findFailure(task, p, ao);
        if (cex) {
          ++failures;
          if (failures <= 3)
            ADD_FAILURE() << "adversary fails from " << p.transpose() << ": "
                          << cex->policy->describe() << ": " << cex->outcome.briefReport();
        }
      }
    }
    EXPECT_EQ(failures, 0u) << runs << " runs";

    // Outside by 2% of the scene size: the adversary must find a failure for ≥ 99%.
    const double margin = 0.02 * diag;
    const PolygonSet near = b.strong.dilated(margin, 16);
    const PolygonSet outside = pr.cspace.free().difference(near);
    const std::vector<Vec2> far = samplesInside(outside, 500, rng);
    ASSERT_GT(far.size(), 100u);
    std::size_t found = 0;
    for (const Vec2& p : far)
      if (findFailure(task, p)) ++found;
    EXPECT_GE(static_cast<double>(found), 0.99 * static_cast<double>(far.size()))
        << found << " of " << far.size();
  }
}

TEST(BackprojectionOracle, GridReachabilityAgreesByArea) {
  const std::vector<Problem> problems = generatedProblems(20);
  int checked = 0;
  for (const Problem& pr : problems) {
    SCOPED_TRACE(pr.name);
    const Backprojection b = backproject(pr.cspace, pr.motion, pr.term, pr.goal);
    ASSERT_FALSE(b.strong.empty());
    const ModelWorld world(pr.cspace);
    const MotionTask task(world, pr.motion, pr.term, pr.goal);
    // A 100 x 100 grid over B's bounding box grown by 25% on each side (clipped to bounds),
    // one point drawn uniformly in each cell (stratified: a regular lattice can line up with
    // B's edges, whose end points define the box, and put a whole row of points exactly on
    // the boundary).
    const Box bb = b.strong.boundingBox();
    const Vec2 pad = 0.25 * (bb.hi() - bb.lo());
    const Box& bounds = pr.cspace.bounds();
    const Vec2 lo = (bb.lo() - pad).cwiseMax(bounds.lo()), hi = (bb.hi() + pad).cwiseMin(bounds.hi());
    const int n = 100;
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> jitter(0.0, 1.0);
    std::size_t both = 0, either = 0, only_b = 0;
    const Pieces strong(b.strong);
    AdversaryOptions ao;
    ao.random_policies = 16;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Vec2 p(lo.x() + (i + jitter(rng)) * (hi.x() - lo.x()) / n,
                     lo.y() + (j + jitter(rng)) * (hi.y() - lo.y()) / n);
        if (world.locate(p) != Containment::kInside) continue;
        const bool in_b = strong.inside(p);
        const bool good = !findFailure(task, p, ao);
        both += (in_b && good);
        either += (in_b || good);
        only_b += (in_b && !good);
        if (in_b && !good && only_b <= 3) ADD_FAILURE() << "the adversary fails from " << p.transpose() << " inside B";
      }
    }
    ASSERT_GT(either, 50u) << "too few grid points in B for an area comparison";
    const double iou = static_cast<double>(both) / static_cast<double>(either);
    EXPECT_GE(iou, 0.98) << "IoU " << iou << " (" << both << " / " << either << "; "
                         << only_b << " in B only, " << either - both - only_b
                         << " only where the adversary found no failure)";
    std::printf("%s: %s, theta %.1f deg, mu %.1f: IoU %.4f over %zu grid points\n", pr.name.c_str(),
                pr.term.on == StopOn::kStick ? "stick" : "contact",
                pr.motion.cone_half_angle / kDeg, pr.motion.friction, iou, either);
    ++checked;
  }
  EXPECT_EQ(checked, 20);
}

}  // namespace
}  // namespace viscon
