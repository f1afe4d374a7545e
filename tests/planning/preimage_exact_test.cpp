// Point-by-point exactness of the planner's preimages (DESIGN §6, "Oracles"): for every
// step of every plan found, thousands of points of the step's preimage — area-uniform, and
// on and near every boundary piece — are run through the exact model world (Executor::runStep)
// under adversarial errors: the cone's extremes, its centre and switches between the
// extremes; image errors at both ends of ±visual_px; sensed-position errors on the rim of the
// ε-ball; sensed normals rotated by ±δ. Every run must end in the step's terminal set, and the
// step's expected set must lie in the next step's preimage (in the goal after the last step).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "viscon/io/scene_reader.h"
#include "viscon/planning/planner.h"
#include "viscon/planning/planning_problem.h"
#include "viscon/planning/random_scene.h"
#include "viscon/sim/executor.h"
#include "viscon/sim/model_world.h"
#include "viscon/sim/velocity_policy.h"

namespace viscon {
namespace {

constexpr int kMinPoints = 2000;

struct Case {
  std::string scene;  // file stem (examples/, tests/planning/data/) or "random<seed>"
  bool force_only = false;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene << (c.force_only ? " force-only" : " vision");
}

std::string caseName(const testing::TestParamInfo<Case>& info) {
  return info.param.scene + (info.param.force_only ? "_force_only" : "_vision");
}

// A generated scene (random_scene.h) as a scene file: a point robot among the obstacles, a
// start ball in free space above the goal edge, moderate errors, and no camera (vision adds
// nothing there: the force-only plan is the plan).
Scene generatedScene(std::uint64_t seed) {
  RandomSceneOptions o;
  o.goal_min_facing = 0.5;
  o.goal_fraction = 0.6;
  const RandomScene r = generateScene(12, seed, o);
  Scene s;
  s.name = "random" + std::to_string(seed);
  s.bounds = {r.bounds.lo().x(), r.bounds.lo().y(), r.bounds.hi().x(), r.bounds.hi().y()};
  for (std::size_t i = 0; i < r.obstacles.size(); ++i)
    s.obstacles.push_back({"o" + std::to_string(i), r.obstacles[i].vertices()});
  s.uncertainty.control_cone_deg = 5.0;
  s.uncertainty.position_sensing = 0.03;
  s.uncertainty.force_normal_deg = 5.0;
  s.uncertainty.friction = 0.0;
  s.uncertainty.start_radius = 0.03;
  s.goal.kind = SceneGoal::Kind::kEdge;
  s.goal.from = r.goal.segments.front().a;
  s.goal.to = r.goal.segments.front().b;
  s.planner.sensing = {Sensing::kForce, Sensing::kPosition};
  s.planner.max_steps = 5;
  // The start: the first point up the goal's outward normal whose ball is free.
  const Segment& g = r.goal.segments.front();
  const Vec2 mid = 0.5 * (g.a + g.b);
  const Vec2 t = (g.b - g.a).normalized();
  const Vec2 n(-t.y(), t.x());  // free side on the left
  const double rho = s.uncertainty.start_radius;
  for (double d = 0.1; d < 3.0; d += 0.05) {
    const Vec2 c = mid + d * n;
    bool free = r.bounds.lo().x() + rho < c.x() && c.x() < r.bounds.hi().x() - rho &&
                r.bounds.lo().y() + rho < c.y() && c.y() < r.bounds.hi().y() - rho;
    for (int k = 0; free && k <= 16; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 16;
      free = r.cspace.isFree(k == 16 ? c : Vec2(c + 1.05 * rho * Vec2(std::cos(a), std::sin(a))));
    }
    if (free) {
      s.uncertainty.start_center = c;
      break;
    }
  }
  return s;
}

Scene loadScene(const std::string& name) {
  if (name.rfind("random", 0) == 0) return generatedScene(std::stoull(name.substr(6)));
  const std::string examples = std::string(VISCON_EXAMPLES_DIR) + "/" + name + ".yaml";
  if (name == "fig3" || name == "fig4") return readSceneFile(examples).scene;
  return readSceneFile(std::string(VISCON_PLANNING_TEST_DATA) + "/" + name + ".yaml").scene;
}

PlannerOptions moderateSearch(bool force_only) {
  PlannerOptions o;
  o.uniform_directions = 16;
  o.critical_directions = 8;
  o.max_steps = 5;
  o.timeout_s = 3600.0;
  if (force_only) o.sensing = std::vector<Sensing>{Sensing::kForce, Sensing::kPosition};
  return o;
}

double segmentDistance(const Vec2& p, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double l2 = e.squaredNorm();
  const double u = l2 > 0.0 ? std::clamp((p - s.a).dot(e) / l2, 0.0, 1.0) : 0.0;
  return (p - (s.a + u * e)).norm();
}

double distanceToSegments(const Vec2& p, const std::vector<Segment>& segments) {
  double d = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) d = std::min(d, segmentDistance(p, s));
  return d;
}

// The boundary pieces (ring edges) of a region.
std::vector<Segment> boundaryPieces(const PolygonSet& region) {
  std::vector<Segment> pieces;
  for (const PolygonWithHoles& p : region.polygons()) {
    const auto ring = [&](const Polygon& poly) {
      const std::vector<Vec2>& v = poly.vertices();
      for (std::size_t i = 0; i < v.size(); ++i) pieces.push_back({v[i], v[(i + 1) % v.size()]});
    };
    ring(p.outer());
    for (const Polygon& h : p.holes()) ring(h);
  }
  return pieces;
}

// A sensed-normal error of fixed sign: the true normal (at a vertex, either edge's) rotated
// by `angle`.
class RotatedNormalSensor final : public NormalSensor {
 public:
  RotatedNormalSensor(double angle, bool second) : angle_(angle), second_(second) {}
  Vec2 sense(const Vec2& a, const Vec2& b) override {
    const Vec2 n = second_ ? b : a;
    const double c = std::cos(angle_), s = std::sin(angle_);
    return Vec2(c * n.x() - s * n.y(), s * n.x() + c * n.y());
  }

 private:
  double angle_;
  bool second_;
};

struct StartPoint {
  Vec2 x;
  std::optional<Contact> contact;
  const char* where;  // "area", "boundary", "near boundary", "segment"
};

// Points of a 2-D preimage: area-uniform ones (rejection in the bounding box), and on every
// boundary piece points on it and at distances 1e-8, 1e-6, 1e-3 of the diagonal and `band`
// inward from it (the closed preimage decides "inward").
std::vector<StartPoint> sampleRegion(const PolygonSet& region, double diagonal, double band,
                                     std::mt19937_64& rng) {
  std::vector<StartPoint> points;
  const Box box = region.boundingBox();
  std::uniform_real_distribution<double> ux(box.lo().x(), box.hi().x()),
      uy(box.lo().y(), box.hi().y()), u01(0.0, 1.0);
  const std::vector<Segment> pieces = boundaryPieces(region);
  const std::vector<double> offsets = {0.0, 1e-8 * diagonal, 1e-6 * diagonal, 1e-3 * diagonal,
                                       band};
  const int per_piece =
      std::max(4, static_cast<int>(1000 / std::max<std::size_t>(1, pieces.size())));
  for (const Segment& s : pieces) {
    const Vec2 t = (s.b - s.a).normalized();
    const Vec2 n(-t.y(), t.x());
    for (int k = 0; k < per_piece; ++k) {
      const double u = (k == 0) ? 0.0 : (k == 1 ? 1.0 : u01(rng));
      const Vec2 on = s.a + u * (s.b - s.a);
      // Exactly located: a point of a boundary piece, or a point pushed off one that lands on
      // another (near a vertex), is on the closure boundary.
      const auto add = [&](const Vec2& p, const char* near) {
        const Containment at = region.locate(p);
        if (at == Containment::kOutside) return;
        points.push_back({p, std::nullopt, at == Containment::kBoundary ? "boundary" : near});
      };
      add(on, "near boundary");
      const double off = offsets[1 + static_cast<std::size_t>(k) % (offsets.size() - 1)];
      for (const double sign : {1.0, -1.0}) add(on + sign * off * n, "near boundary");
    }
  }
  int near = 0;
  for (const StartPoint& p : points) near += std::string(p.where) == "near boundary";
  const int area_points = std::max(1500, kMinPoints - near);
  for (int got = 0, tries = 0; got < area_points && tries < 200 * area_points; ++tries) {
    const double y = uy(rng);  // in sequence (y first, as GCC ordered the arguments)
    const Vec2 p(ux(rng), y);
    const Containment at = region.locate(p);
    if (at == Containment::kOutside) continue;
    points.push_back({p, std::nullopt, at == Containment::kBoundary ? "boundary" : "area"});
    ++got;
  }
  return points;
}

// Points of a 1-D preimage: the segments' ends and points uniform in length.
std::vector<StartPoint> sampleSegments(const std::vector<Segment>& segments, std::mt19937_64& rng) {
  std::vector<StartPoint> points;
  double total = 0.0;
  for (const Segment& s : segments) total += (s.b - s.a).norm();
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const Segment& s : segments) {
    points.push_back({s.a, std::nullopt, "segment end"});
    points.push_back({s.b, std::nullopt, "segment end"});
    const int n = std::max(8, static_cast<int>(kMinPoints * (s.b - s.a).norm() / total));
    for (int k = 0; k < n; ++k)
      points.push_back({s.a + u01(rng) * (s.b - s.a), std::nullopt, "segment"});
  }
  return points;
}

// The contact of a point on the free-space boundary (within `tol` of an edge): x snapped onto
// the nearest obstacle edge (at its ends: the vertex).
std::optional<std::pair<Vec2, Contact>> snapToBoundary(const ModelWorld& world, const Vec2& x,
                                                       double tol) {
  int best = -1;
  double best_d = tol, best_u = 0.0;
  for (std::size_t e = 0; e < world.edges().size(); ++e) {
    const BoundaryEdge& b = world.edges()[e];
    const Vec2 d = b.b - b.a;
    const double u = std::clamp((x - b.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double dist = (x - (b.a + u * d)).norm();
    if (dist <= best_d) best = static_cast<int>(e), best_d = dist, best_u = u;
  }
  if (best < 0) return std::nullopt;
  const BoundaryEdge& b = world.edges()[static_cast<std::size_t>(best)];
  const double len = (b.b - b.a).norm();
  if (best_u * len <= tol) {
    const int prev = world.previousEdge(best);
    return std::make_pair(b.a, Contact{prev, best});
  }
  if ((1.0 - best_u) * len <= tol) return std::make_pair(b.b, Contact{best, world.nextEdge(best)});
  return std::make_pair(Vec2(b.a + best_u * (b.b - b.a)), Contact{best, -1});
}

// Failing runs grouped by step, failure kind and where the start lay; one example each.
struct FailureGroup {
  int step = 0;
  std::string kind;   // the executor's failure reason, or "terminal tolerance"
  std::string where;  // the start's kind of point
  std::size_t runs = 0, points = 0;
  Vec2 last_point = Vec2(std::nan(""), 0.0);
  std::string example;
};

std::string describeStep(const PlanStep& s) {
  std::string text;
  if (s.action == PlanStep::Action::kAlongSurface)
    text = "along " + s.surface + (s.toward_camera ? " toward" : " away from") + " the camera";
  else if (s.action == PlanStep::Action::kVisualCompliant)
    text = "vision + force";
  else
    text = "move (" + std::to_string(s.velocity.x()) + ", " + std::to_string(s.velocity.y()) + ")";
  switch (s.stop) {
    case StopOn::kContact:
      return text + (s.stop_normal.norm() > 0 ? " until contact with normal" : " until contact");
    case StopOn::kStick:
      return text + " until stick";
    case StopOn::kCrossing:
      return text + " until crossing " + s.stop_surface;
    case StopOn::kRegion:
      return text + " until sensed position in a region";
    case StopOn::kRelease:
      return text + " until release";
  }
  return text;
}

class PreimageExact : public testing::TestWithParam<Case> {};

TEST_P(PreimageExact, EveryPreimagePointReachesTheExpectedSet) {
  const Case& c = GetParam();
  const auto t0 = std::chrono::steady_clock::now();
  const Scene scene = loadScene(c.scene);
  const Plan plan = viscon::plan(scene, moderateSearch(c.force_only));
  ASSERT_EQ(plan.status, PlanStatus::kFound) << c.scene << ": " << plan.message;
  ASSERT_FALSE(plan.steps.empty());
  const Executor executor(scene, plan);
  const PlanningProblem problem = makeProblem(scene);
  const ModelWorld& world = executor.world();
  const double diagonal = world.diagonal();
  const double strict = 1e-9 * diagonal;  // the model world's own tolerance
  const double theta = problem.motion.cone_half_angle;
  const double delta = problem.normal_error;
  const double eps = problem.position_sensing;
  const double px = scene.uncertainty.visual_px;
  double band = 0.0;
  for (const CSpaceSurface& s : problem.surfaces) band = std::max(band, s.band_half_width);
  if (band == 0.0) band = 1e-2 * diagonal;
  std::mt19937_64 rng(12345);
  std::vector<FailureGroup> failures;
  std::size_t runs = 0, points_total = 0, skipped_total = 0;

  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& step = plan.steps[k];
    const int number = static_cast<int>(k);
    const bool two_d = step.action == PlanStep::Action::kMove;
    std::vector<StartPoint> points = two_d ? sampleRegion(step.preimage, diagonal, band, rng)
                                           : sampleSegments(step.preimage_segments, rng);
    ASSERT_FALSE(points.empty()) << "step " << k << " has an empty preimage";
    const auto on_closure = [](const StartPoint& q) {
      return std::string(q.where) == "boundary" || std::string(q.where) == "segment end";
    };
    // Points within the model world's tolerance of a boundary piece (rounding can push a
    // point computed on one to either side) count as closure points.
    const std::vector<Segment> pieces =
        two_d ? boundaryPieces(step.preimage) : std::vector<Segment>{};
    for (StartPoint& q : points) {
      if (two_d && std::string(q.where) != "boundary" && distanceToSegments(q.x, pieces) <= strict)
        q.where = "boundary";
      if (!two_d)
        for (const Segment& e : step.preimage_segments)
          if ((q.x - e.a).norm() <= strict || (q.x - e.b).norm() <= strict) q.where = "segment end";
    }
    const std::size_t closure_points =
        static_cast<std::size_t>(std::count_if(points.begin(), points.end(), on_closure));
    // The errors of this step, at the extremes of their bounds.
    std::vector<StepErrors> errors;
    std::vector<std::unique_ptr<VelocityPolicy>> policies;
    std::vector<std::unique_ptr<NormalSensor>> sensors;
    if (two_d) {
      const double T = diagonal;  // motions happen over the scene's length
      policies.push_back(std::make_unique<ConstantPolicy>(-1.0));
      policies.push_back(std::make_unique<ConstantPolicy>(1.0));
      policies.push_back(std::make_unique<ConstantPolicy>(0.0));
      for (const double f : {0.02, 0.1, 0.3}) {
        policies.push_back(
            std::make_unique<SwitchingPolicy>(-1.0, 1.0, std::vector<double>{f * T}));
        policies.push_back(
            std::make_unique<SwitchingPolicy>(1.0, -1.0, std::vector<double>{f * T}));
      }
      policies.push_back(std::make_unique<SwitchingPolicy>(
          -1.0, 1.0, std::vector<double>{0.05 * T, 0.1 * T, 0.15 * T, 0.2 * T}));
      if (step.stop == StopOn::kContact && step.stop_normal.norm() > 0.0)
        for (const double a : {-delta, delta})
          for (const bool second : {false, true})
            sensors.push_back(std::make_unique<RotatedNormalSensor>(a, second));
      std::vector<Vec2> position_errors = {Vec2::Zero()};
      if (step.stop == StopOn::kRegion) {
        position_errors.clear();
        for (int j = 0; j < 8; ++j) {
          const double a = 2.0 * std::numbers::pi * j / 8;
          position_errors.push_back(eps * Vec2(std::cos(a), std::sin(a)));
        }
      }
      std::vector<double> images = {0.0};
      if (step.stop == StopOn::kCrossing) images = {-px, px};
      std::vector<NormalSensor*> sensor_choices = {nullptr};
      for (auto& s : sensors) sensor_choices.push_back(s.get());
      for (auto& p : policies)
        for (const Vec2& e : position_errors)
          for (const double eta : images)
            for (NormalSensor* s : sensor_choices) {
              StepErrors err;
              err.policy = p.get();
              err.position = e;
              err.image_px = eta;
              err.normal_sensor = s;
              errors.push_back(err);
            }
    } else {
      for (const double eta : {-px, px}) {
        if (step.action == PlanStep::Action::kVisualCompliant) {
          for (const double tilt : {0.0, theta}) {
            StepErrors err;
            err.image_px = eta;
            err.tilt = tilt;
            errors.push_back(err);
          }
        } else {
          StepErrors err;
          err.image_px = eta;
          errors.push_back(err);
        }
      }
    }

    std::size_t used = 0, skipped = 0, step_failures = 0;
    for (StartPoint& p : points) {
      // A 1-D preimage on the contact edges starts in contact: snap it onto its edge.
      if (!two_d) {
        if (const auto snapped = snapToBoundary(world, p.x, 1e-7 * diagonal)) {
          if (step.action == PlanStep::Action::kVisualCompliant) {
            p.x = snapped->first;
            p.contact = snapped->second;
          }
        }
      }
      if (!p.contact && world.locate(p.x) == Containment::kOutside) {
        ++skipped;  // off the model world's rounded free space by a rounding
        continue;
      }
      ++used;
      for (const StepErrors& err : errors) {
        ++runs;
        const TrialResult r = executor.runStep(number, p.x, err, p.contact);
        std::string why;
        if (!r.success) {
          why = std::string(toString(r.reason)) + ": " + r.detail;
        } else if (step.stop != StopOn::kCrossing && step.stop != StopOn::kRegion) {
          // Terminal sets of contact, stick and release steps: the expected set itself, at
          // the model world's tolerance.
          const double d =
              std::min(distanceToSegments(r.point, step.expected_segments),
                       step.expected_region.empty()
                           ? std::numeric_limits<double>::infinity()
                           : (step.expected_region.locate(r.point) != Containment::kOutside
                                  ? 0.0
                                  : executor.distanceToTerminalSet(number, r.point)));
          if (d > strict)
            why = "ended at (" + std::to_string(r.point.x()) + ", " + std::to_string(r.point.y()) +
                  "), " + std::to_string(d) + " from the expected set (tolerance " +
                  std::to_string(strict) + ")";
        }
        if (!why.empty()) {
          ++step_failures;
          // Where the start lies: on the workspace bounds (a closed preimage may reach them),
          // on a boundary piece of the preimage, near one, inside.
          bool on_bounds = false;
          for (const BoundaryEdge& b : world.edges())
            if (b.kind == BoundaryEdge::kBounds && segmentDistance(p.x, {b.a, b.b}) <= strict)
              on_bounds = true;
          const std::string where = on_bounds ? std::string("on the workspace bounds") : p.where;
          const std::string kind =
              r.success ? std::string("terminal tolerance") : std::string(toString(r.reason));
          auto g = std::find_if(failures.begin(), failures.end(), [&](const FailureGroup& f) {
            return f.step == number && f.kind == kind && f.where == where;
          });
          if (g == failures.end()) {
            char start[96];
            std::snprintf(start, sizeof start, "(%.17g, %.17g)", p.x.x(), p.x.y());
            failures.push_back({number, kind, where, 0, 0, Vec2(std::nan(""), 0.0),
                                "from " + std::string(start) + ", policy " +
                                    (err.policy ? err.policy->describe() : std::string("none")) +
                                    ", position error (" + std::to_string(err.position.x()) + ", " +
                                    std::to_string(err.position.y()) + "), image error " +
                                    std::to_string(err.image_px) + " px, tilt " +
                                    std::to_string(err.tilt) + ": " + why});
            g = failures.end() - 1;
          }
          ++g->runs;
          if (!(g->last_point == p.x)) ++g->points, g->last_point = p.x;
        }
      }
    }
    points_total += used;
    skipped_total += skipped;
    std::printf(
        "[ %s %s ] step %zu (%s): %zu points (%zu off the model world's free space), "
        "%zu error settings, %zu failing runs\n",
        c.scene.c_str(), c.force_only ? "force-only" : "vision", k, describeStep(step).c_str(),
        used, skipped, errors.size(), step_failures);
    EXPECT_GE(used, static_cast<std::size_t>(kMinPoints) * 9 / 10)
        << "step " << k << ": too few points sampled";
    EXPECT_GT(closure_points, 0u) << "step " << k << ": no closure-boundary points sampled";

    // The expected set lies in the next step's preimage (in the goal after the last step).
    const auto inNext = [&](const Vec2& q) {
      if (k + 1 == plan.steps.size()) return executor.inGoal(q);
      const PlanStep& next = plan.steps[k + 1];
      if (next.action == PlanStep::Action::kMove) return next.preimage.contains(q);
      return distanceToSegments(q, next.preimage_segments) <= strict;
    };
    for (const Segment& s : step.expected_segments)
      for (int j = 0; j <= 64; ++j) {
        const Vec2 q = s.a + (j / 64.0) * (s.b - s.a);
        EXPECT_TRUE(inNext(q)) << "step " << k << ": expected point (" << q.x() << ", " << q.y()
                               << ") is not in the next step's preimage";
      }
    if (!step.expected_region.empty()) {
      if (k + 1 < plan.steps.size() && plan.steps[k + 1].action == PlanStep::Action::kMove) {
        EXPECT_TRUE(step.expected_region.difference(plan.steps[k + 1].preimage).empty())
            << "step " << k << ": the expected region is not in the next step's preimage";
      } else {
        for (const Segment& s : boundaryPieces(step.expected_region))
          EXPECT_TRUE(inNext(s.a)) << "step " << k << ": expected region vertex (" << s.a.x()
                                   << ", " << s.a.y() << ") is not in the next preimage";
      }
    }
  }
  for (const FailureGroup& f : failures)
    ADD_FAILURE() << c.scene << (c.force_only ? " force-only" : " vision") << ", step " << f.step
                  << " [" << describeStep(plan.steps[static_cast<std::size_t>(f.step)])
                  << "]: " << f.runs << " failing runs from " << f.points << " start points "
                  << f.where << " (" << f.kind << "); e.g. " << f.example;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[ %s %s ] %zu steps, %zu points (%zu off the model world's free space), %zu runs, "
      "%zu failure groups, %.2f s (planning %.2f s)\n",
      c.scene.c_str(), c.force_only ? "force-only" : "vision", plan.steps.size(), points_total,
      skipped_total, runs, failures.size(), seconds, plan.planning_ms / 1000.0);
  EXPECT_GT(runs, 0u);
}

// The cases checked: every scene and sensing for which the moderate search finds a plan
// (fig4 force-only, covered_hole, friction force-only, large_uncertainty force-only,
// narrow_hole force-only, second_hole force-only, random2, random4 and random20 have none —
// a closed search or the step limit; goal_in_free_space's goal is not on one C-obstacle
// edge; start_in_obstacle's start is not free), each as {scene, force-only}. The generated
// scenes have no camera: their scene sensing is force and position, so only the force-only
// case is listed.
//
// Each case checks points inside every preimage (at least 1e-9 of the diagonal in), points
// near its boundary, and points exactly on its closure boundary (boundary pieces, vertices,
// the ends of 1-D preimages): the planner reports closed preimages that leave out the
// arrangement's bad cells (BackprojectionOptions::closure_margin) — the workspace bounds,
// convex corners from which a cone extreme slides away, contact pieces where a release
// fires at once, a visual surface's near end, and the out-of-view end of a vision + force
// segment all failed before.
const Case kCases[] = {
    {"fig3", false},
    {"fig3", true},
    {"fig4", false},
    {"camera_blind", false},
    {"camera_blind", true},
    {"camera_right", false},
    {"camera_right", true},
    {"fig3_two_features", false},
    {"fig3_two_features", true},
    {"friction", false},
    {"large_uncertainty", false},
    {"narrow_hole", false},
    {"second_hole", false},
    {"small_cone", false},
    {"small_cone", true},
    {"start_above_hole", false},
    {"start_above_hole", true},
    {"wide_hole", false},
    {"wide_hole", true},
    {"random1", true},
    {"random3", true},
    {"random5", true},
    {"random6", true},
    {"random7", true},
    {"random8", true},
    {"random9", true},
    {"random10", true},
    {"random11", true},
    {"random12", true},
    {"random13", true},
    {"random14", true},
    {"random15", true},
    {"random16", true},
    {"random17", true},
    {"random18", true},
    {"random19", true},
};

INSTANTIATE_TEST_SUITE_P(Plans, PreimageExact, testing::ValuesIn(kCases), caseName);

}  // namespace
}  // namespace viscon
