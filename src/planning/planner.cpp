// Preimage back-chaining (LMT) with visual constraint surfaces as recognizable,
// frictionless, passable termination sets (paper §6, DESIGN §6).
#include "viscon/planning/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include "viscon/camera/camera2d.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/planning/backprojection.h"
#include "viscon/geometry/segment_distance.h"
#include "viscon/planning/critical_directions.h"
#include "viscon/surfaces/point_surface2d.h"

namespace viscon {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// The pieces of the closed segment s inside the closed region `region`.
std::vector<Segment> clipSegment(const Segment& s, const PolygonSet& region) {
  std::vector<Segment> out;
  if (region.empty()) return out;
  switch (region.classifySegment(s.a, s.b)) {
    case SegmentPlacement::kInside: return {s};
    case SegmentPlacement::kOutside: return out;
    case SegmentPlacement::kCrosses: break;
  }
  std::vector<double> ts{0.0, 1.0};
  const Vec2 d = s.b - s.a;
  for (const PolygonWithHoles& p : region.polygons()) {
    std::vector<const Polygon*> rings{&p.outer()};
    for (const Polygon& h : p.holes()) rings.push_back(&h);
    for (const Polygon* r : rings) {
      for (std::size_t i = 0; i < r->size(); ++i) {
        const Vec2 a = r->vertex(i), b = r->vertex(i + 1);
        const Vec2 e = b - a;
        const double den = cross2(d, e);
        if (den == 0.0) {
          // Collinear overlap: its end points.
          if (std::abs(cross2(a - s.a, d)) <= 1e-15 * d.squaredNorm()) {
            for (const Vec2& q : {a, b}) {
              const double t = (q - s.a).dot(d) / d.squaredNorm();
              if (t > 0.0 && t < 1.0) ts.push_back(t);
            }
          }
          continue;
        }
        const double t = cross2(a - s.a, e) / den;
        const double u = cross2(a - s.a, d) / den;
        if (t > 0.0 && t < 1.0 && u >= -1e-12 && u <= 1.0 + 1e-12) ts.push_back(t);
      }
    }
  }
  std::sort(ts.begin(), ts.end());
  const double len = d.norm();
  std::optional<double> open;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    if ((ts[i + 1] - ts[i]) * len < 1e-12) continue;
    const bool in = region.contains(s.a + 0.5 * (ts[i] + ts[i + 1]) * d);
    if (in && !open) open = ts[i];
    if (!in && open) {
      out.push_back({s.a + *open * d, s.a + ts[i] * d});
      open.reset();
    }
  }
  if (open) out.push_back({s.a + *open * d, s.b});
  // Keep pieces that are really inside (classifySegment is exact).
  std::vector<Segment> kept;
  for (const Segment& piece : out)
    if ((piece.b - piece.a).norm() > 1e-12 * std::max(1.0, len) &&
        region.classifySegment(piece.a, piece.b) == SegmentPlacement::kInside)
      kept.push_back(piece);
  return kept;
}

double totalLength(const std::vector<Segment>& segments) {
  double l = 0.0;
  for (const Segment& s : segments) l += (s.b - s.a).norm();
  return l;
}

// A thin closed rectangle around each segment.
PolygonSet thicken(const std::vector<Segment>& segments, double half_width) {
  std::vector<Polygon> rects;
  for (const Segment& s : segments) {
    const Vec2 t = (s.b - s.a).normalized();
    const Vec2 n = rotateCcw90(t) * half_width;
    const Vec2 a = s.a - t * half_width, b = s.b + t * half_width;
    rects.push_back(Polygon({a - n, b - n, b + n, a + n}, "surface piece"));
  }
  return PolygonSet::unionOf(rects);
}

}  // namespace

std::string_view toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound: return "found";
    case PlanStatus::kInfeasible: return "infeasible";
    case PlanStatus::kStepLimit: return "step_limit";
    case PlanStatus::kPruned: return "pruned";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kInvalidGoal: return "invalid_goal";
  }
  return "?";
}

double PlanStep::preimageSize() const {
  return action == Action::kMove ? preimage.area() : totalLength(preimage_segments);
}

std::vector<Segment> visionForceConvergence(const PlanningProblem& p);

PlanningProblem makeProblem(const Scene& scene) {
  const Box bounds(Vec2(scene.bounds.xmin, scene.bounds.ymin),
                   Vec2(scene.bounds.xmax, scene.bounds.ymax), "world.bounds");
  std::vector<Polygon> obstacles;
  for (const SceneObstacle& o : scene.obstacles)
    obstacles.emplace_back(o.polygon, "obstacle " + o.name);
  std::optional<Polygon> robot;
  if (!scene.robot.isPoint()) robot = Polygon(scene.robot.shape, "robot.shape");
  PlanningProblem p{CSpace(bounds, obstacles, robot)};
  const SceneUncertainty& u = scene.uncertainty;
  p.motion.cone_half_angle = u.control_cone_deg * kDeg;
  p.motion.friction = u.friction;
  p.start = u.start_center;
  p.start_radius = u.start_radius;
  const double diag = (bounds.hi() - bounds.lo()).norm();
  const double r = std::max(u.start_radius, 1e-9 * diag);
  // The circumscribing 32-gon contains the disc: requiring it inside a preimage is safe.
  p.start_ball = PolygonSet(Polygon::regular(p.start, r / std::cos(kPi / 32), 32));
  if (scene.goal.kind == SceneGoal::Kind::kEdge) {
    p.goal.segments.push_back(Segment{scene.goal.from, scene.goal.to});
  } else {
    p.goal_is_region = true;
    p.goal.region = PolygonSet(Polygon(scene.goal.region, "goal.region"));
  }
  p.position_sensing = u.position_sensing;
  p.normal_error = u.force_normal_deg * kDeg;
  p.sensing = scene.planner.sensing;
  p.max_steps = scene.planner.max_steps;

  p.p_hat = scene.robot.point;
  if (scene.camera) {
    const SceneCamera& c = *scene.camera;
    const Camera2D camera = Camera2D::fromCentre(c.center, c.look, c.focal_length,
                                                 LineSensor::fromSize(c.width, c.pixels));
    p.camera = camera;
    for (const SceneFeature& f : scene.features) {
      CSpaceSurface s;
      s.name = f.name;
      const Vec2 to = f.point - camera.centre();
      const double sa = to.norm();
      if (sa == 0.0) throw InputError("feature " + f.name + ": at the camera centre");
      const Vec2 dir = to / sa;
      s.toward_camera = -dir;
      // Visible extent of the ray c + s·dir: up to where it first enters an obstacle's
      // interior (beyond that, P̂ would be hidden).
      std::vector<double> hits{sa};
      const Vec2 far = camera.centre() + dir * (2.0 * diag + sa);
      for (const Polygon& o : obstacles)
        for (std::size_t i = 0; i < o.size(); ++i)
          if (auto t = rayHitsSegment(camera.centre(), dir, Segment{o.vertex(i), o.vertex(i + 1)}))
            hits.push_back(*t);
      hits.push_back((far - camera.centre()).norm());
      std::sort(hits.begin(), hits.end());
      double block = hits.back();
      bool visible = true;
      for (std::size_t i = 0; i + 1 < hits.size(); ++i) {
        const double mid = 0.5 * (hits[i] + hits[i + 1]);
        if (hits[i + 1] - hits[i] < 1e-12 * diag) continue;
        bool inside = false;
        for (const Polygon& o : obstacles)
          inside = inside || o.locate(camera.centre() + dir * mid) == Containment::kInside;
        if (inside) {
          block = hits[i];
          if (mid < sa) visible = false;
          break;
        }
      }
      const PointSurface2D ws(camera, f.point, SurfaceOptions{0.0, 0.5, f.name});
      s.in_view = visible && ws.inFieldOfView();
      // Configuration-space segment: P̂ on the ray from just in front of the camera to the
      // block, translated by −p̂, clipped to the bounds.
      const Vec2 off = -scene.robot.point;
      const double near = std::max(c.focal_length * 1.001, 1e-6 * diag);
      Vec2 a = camera.centre() + dir * near + off, b = camera.centre() + dir * block + off;
      // Clip [a, b] to the bounds (Liang–Barsky).
      double t0 = 0.0, t1 = 1.0;
      const Vec2 d = b - a;
      bool empty = false;
      for (int k = 0; k < 2 && !empty; ++k) {
        const double lo = bounds.lo()[k], hi = bounds.hi()[k];
        if (d[k] == 0.0) {
          if (a[k] < lo || a[k] > hi) empty = true;
          continue;
        }
        double ta = (lo - a[k]) / d[k], tb = (hi - a[k]) / d[k];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 >= t1) empty = true;
      }
      if (empty) {
        s.in_view = false;
        s.segment = Segment{a, b};
      } else {
        s.segment = Segment{a + t0 * d, a + t1 * d};
      }
      // Band: the wedge of image half-width visual_px pixels, over the same depths.
      if (u.visual_px > 0.0 && s.in_view) {
        const double sigma = ws.sigma();
        const auto lambdaAt = [&](double dist) { return (sa - dist) / (sigma * sa); };
        const double d0 = (s.segment.a - off - camera.centre()).norm();
        const double d1 = (s.segment.b - off - camera.centre()).norm();
        const double lmax = std::min(lambdaAt(d0), 0.999 / sigma);
        const double lmin = lambdaAt(d1);
        if (lmax > lmin) {
          const PointSurface2D band_surface(camera, f.point, SurfaceOptions{lmin, lmax, f.name});
          std::vector<Vec2> poly = band_surface.configurationSpace(scene.robot.point).bandPolygon(u.visual_px);
          s.band = PolygonSet(Polygon::anyOrientation(poly, "band of " + f.name));
          s.band_half_width =
              u.visual_px * camera.sensor().pixel_width * (d1 + 1e-9) / c.focal_length;
        }
      }
      p.surfaces.push_back(std::move(s));
    }
  }
  return p;
}

namespace {

// The commanded directions tried for a goal: `uniform` evenly spaced ones, plus at most
// `critical_cap` (an even subsample) of the scene's edge-critical directions (no vertex
// pairs), each taken 1e-4 rad to both sides: the structure is constant between critical
// directions, so one direction just beside each stands for it.
std::vector<Vec2> candidateDirections(const PlanningProblem& p, const std::vector<Segment>& goals,
                                      int uniform, std::size_t critical_cap) {
  std::vector<double> angles;
  const int m = std::max(4, uniform);
  for (int i = 0; i < m; ++i) angles.push_back(-kPi + (i + 0.5) * 2.0 * kPi / m);
  CriticalDirectionOptions co;
  co.vertex_pairs = false;
  std::vector<double> extra;
  for (const double a : criticalDirections(p.cspace.boundaryEdges(), goals,
                                           p.motion.cone_half_angle, p.motion.friction, co)) {
    extra.push_back(wrapAngle(a + 1e-4));
    extra.push_back(wrapAngle(a - 1e-4));
  }
  if (extra.size() > critical_cap) {
    std::vector<double> sub;
    for (std::size_t i = 0; i < critical_cap; ++i) sub.push_back(extra[i * extra.size() / critical_cap]);
    extra = std::move(sub);
  }
  angles.insert(angles.end(), extra.begin(), extra.end());
  std::vector<Vec2> out;
  for (const double a : angles) out.emplace_back(std::cos(a), std::sin(a));
  return out;
}

struct Node {
  int parent = -1;  // the node whose preimage this step's terminal set lies in (next step)
  int depth = 1;    // steps from here to the goal
  PlanStep step;
  int surface = -1;  // kAlongSurface: the surface index
  double size = 0.0;
  // Contact-edge pieces from which this step succeeds (the edge cells of the strong
  // backprojection): where a previous step may end in contact.
  std::vector<Segment> good_contacts;
};

class Search {
 public:
  Search(const PlanningProblem& p, const PlannerOptions& o) : p_(p), o_(o) {
    sensing_ = o.sensing ? *o.sensing : p.sensing;
    max_steps_ = o.max_steps ? *o.max_steps : p.max_steps;
    const auto uses = [&](Sensing s) {
      return std::find(sensing_.begin(), sensing_.end(), s) != sensing_.end();
    };
    vision_ = uses(Sensing::kVision);
    position_ = uses(Sensing::kPosition);
    force_ = uses(Sensing::kForce);
    const Box& b = p.cspace.bounds();
    scale_ = (b.hi() - b.lo()).norm();
  }

  Plan run(const std::string& name);

 private:
  using Clock = std::chrono::steady_clock;
  bool timedOut() const {
    return std::chrono::duration<double>(Clock::now() - t0_).count() > o_.timeout_s;
  }
  std::vector<Vec2> directions(const std::vector<Segment>& goals) const;
  void backprojectAll(int parent, int depth, const Termination& term, const Goal& goal,
                      const BackprojectionOptions& bo, PlanStep proto, std::vector<Node>& out);
  void expand(int index, std::vector<Node>& out);
  std::vector<Segment> alongSurface(std::size_t i, bool toward,
                                   const std::vector<Segment>& contacts) const;
  void alongSurfaceNodes(int parent, int depth, const std::vector<Segment>& contacts,
                         std::vector<Node>& out);
  bool containsStart(const PolygonSet& pre) const {
    return !pre.empty() && p_.start_ball.difference(pre).empty();
  }
  bool fresh(const std::string& key) { return seen_.insert(key).second; }
  bool dominated(const Node& n, const std::vector<Node>& kept) const;

  const PlanningProblem& p_;
  const PlannerOptions& o_;
  std::vector<Sensing> sensing_;
  int max_steps_ = 8;
  bool vision_ = false, position_ = false, force_ = false;
  double scale_ = 1.0;
  Clock::time_point t0_;
  std::vector<Node> nodes_;
  std::set<std::string> seen_;
  std::size_t backprojections_ = 0;
  bool pruned_ = false;
  bool found_ = false;  // a preimage of the level being built contains the start
};

std::string key(const char* kind, int surface, const std::vector<Segment>& segs, double area) {
  std::ostringstream k;
  k.precision(9);
  k << kind << ':' << surface << ':' << area;
  for (const Segment& s : segs) k << ';' << s.a.x() << ',' << s.a.y() << ',' << s.b.x() << ',' << s.b.y();
  return k.str();
}

std::vector<Vec2> Search::directions(const std::vector<Segment>& goals) const {
  return candidateDirections(p_, goals, o_.uniform_directions,
                             static_cast<std::size_t>(std::max(0, o_.critical_directions)));
}

void Search::backprojectAll(int parent, int depth, const Termination& term, const Goal& goal,
                            const BackprojectionOptions& bo, PlanStep proto,
                            std::vector<Node>& out) {
  BackprojectionOptions opts = bo;
  opts.weak = false;
  for (const Vec2& d : directions(goal.segments)) {
    if (timedOut()) return;
    MotionModel m = p_.motion;
    m.velocity = d;
    const Backprojection b = backproject(p_.cspace, m, term, goal, opts);
    ++backprojections_;
    if (b.strong.empty()) continue;
    Node n;
    n.parent = parent;
    n.depth = depth;
    n.step = proto;
    n.step.velocity = d;
    n.step.preimage = b.strong;
    n.size = b.strong.area();
    for (const BoundaryPiece& piece : b.boundary)
      if (piece.good && (piece.segment.b - piece.segment.a).norm() > 1e-9 * scale_)
        n.good_contacts.push_back(piece.segment);
    if (n.size <= 1e-12 * scale_ * scale_) continue;
    if (containsStart(n.step.preimage)) found_ = true;
    out.push_back(std::move(n));
  }
}

std::vector<Segment> Search::alongSurface(std::size_t i, bool toward,
                                          const std::vector<Segment>& contacts) const {
  const CSpaceSurface& s = p_.surfaces[i];
  const Vec2 a = s.segment.a, d = s.segment.b - s.segment.a;
  const double tol = 1e-12 * scale_;
  // The servo holds P̂ within the band, so the contact point moves along the edge as P̂'s
  // line shifts across the band; the lines checked below sample that shift, and a small
  // margin keeps the contacts off the accepted pieces' very ends.
  const double w = 0.25 * s.band_half_width + 1e-9 * scale_;
  const auto accepted = [&](const Vec2& q) {
    for (const Segment& c : contacts) {
      const Vec2 e = c.b - c.a;
      const double len = e.norm();
      if (len <= 2.0 * w) continue;
      const double t = (q - c.a).dot(e) / len;
      const double off = std::abs(cross2(e, q - c.a)) / len;
      if (off <= 1e-9 * scale_ && t >= w && t <= len - w) return true;
    }
    return false;
  };
  // The free runs of one line parallel to the surface (shifted by `shift`), each ended in
  // the direction of motion by a contact that is accepted; as intervals of t along d.
  const auto acceptedRuns = [&](const Vec2& shift) {
    const Vec2 o = a + shift;
    std::vector<double> ts{0.0, 1.0};
    for (const BoundaryEdge& e : p_.cspace.boundaryEdges())
      if (auto t = rayHitsSegment(o, d, Segment{e.a, e.b}); t && *t < 1.0) ts.push_back(*t);
    std::sort(ts.begin(), ts.end());
    std::vector<std::pair<double, double>> runs;
    for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
      if ((ts[k + 1] - ts[k]) * d.norm() < tol) continue;
      if (!p_.cspace.isFree(o + 0.5 * (ts[k] + ts[k + 1]) * d)) continue;
      if (!runs.empty() && std::abs(runs.back().second - ts[k]) * d.norm() < tol)
        runs.back().second = ts[k + 1];  // through a point where the line touches
      else
        runs.emplace_back(ts[k], ts[k + 1]);
    }
    std::vector<std::pair<double, double>> ok;
    const Box& b = p_.cspace.bounds();
    for (const auto& [t0, t1] : runs) {
      // Moving away from the camera increases t (segment.a is the end near the camera).
      const double end = toward ? t0 : t1;
      const Vec2 q = o + end * d;
      // The run must end on a C-obstacle edge, not at the bounds or the clipped end.
      if (q.x() <= b.lo().x() || q.x() >= b.hi().x() || q.y() <= b.lo().y() || q.y() >= b.hi().y())
        continue;
      if ((end == 0.0 || end == 1.0) && p_.cspace.isFree(q + (toward ? -1e-9 : 1e-9) * d)) continue;
      if (accepted(q)) ok.emplace_back(t0, t1);
    }
    return ok;
  };
  // The centre line and lines across the band (at ±1/2 and ±1 of its largest half-width,
  // parallel): a point of the surface belongs to the preimage only if the motion along
  // every one of them ends in an accepted contact. (Otherwise a motion that grazes a
  // corner on the centre line, such as the feature's own vertex, may end on the face
  // beside it.)
  std::vector<std::pair<double, double>> keep = acceptedRuns(Vec2::Zero());
  if (s.band_half_width > 0.0) {
    const Vec2 n = rotateCcw90(d.normalized()) * s.band_half_width;
    for (const Vec2& shift : {n, Vec2(-n), Vec2(0.5 * n), Vec2(-0.5 * n)}) {
      const auto other = acceptedRuns(shift);
      std::vector<std::pair<double, double>> both;
      for (const auto& [a0, a1] : keep)
        for (const auto& [b0, b1] : other) {
          const double lo = std::max(a0, b0), hi = std::min(a1, b1);
          if ((hi - lo) * d.norm() > tol) both.emplace_back(lo, hi);
        }
      keep = std::move(both);
    }
  }
  std::vector<Segment> out;
  for (const auto& [t0, t1] : keep)
    if ((t1 - t0) * d.norm() > 1e-9 * scale_) out.push_back(Segment{a + t0 * d, a + t1 * d});
  return out;
}

void Search::alongSurfaceNodes(int parent, int depth, const std::vector<Segment>& contacts,
                               std::vector<Node>& out) {
  for (std::size_t i = 0; i < p_.surfaces.size(); ++i) {
    if (!p_.surfaces[i].in_view) continue;
    for (const bool toward : {false, true}) {
      std::vector<Segment> pieces = alongSurface(i, toward, contacts);
      if (pieces.empty()) continue;
      if (!fresh(key(toward ? "along+" : "along-", static_cast<int>(i), pieces, 0.0))) continue;
      Node n;
      n.parent = parent;
      n.depth = depth;
      n.surface = static_cast<int>(i);
      n.step.action = PlanStep::Action::kAlongSurface;
      n.step.surface = p_.surfaces[i].name;
      n.step.toward_camera = toward;
      n.step.velocity =
          toward ? p_.surfaces[i].toward_camera : Vec2(-p_.surfaces[i].toward_camera);
      n.step.stop = StopOn::kContact;
      n.step.expected_segments = contacts;
      n.step.preimage_segments = pieces;
      n.size = totalLength(pieces);
      out.push_back(std::move(n));
    }
  }
}

void Search::expand(int index, std::vector<Node>& out) {
  const Node parent = nodes_[static_cast<std::size_t>(index)];
  const int depth = parent.depth + 1;
  if (parent.step.action == PlanStep::Action::kAlongSurface) {
    // Reach the surface at its 1-D preimage: a guarded move terminated by the crossing.
    const CSpaceSurface& s = p_.surfaces[static_cast<std::size_t>(parent.surface)];
    if (!fresh(key("cross1d", parent.surface, parent.step.preimage_segments, 0.0))) return;
    Termination term;
    term.on = StopOn::kCrossing;
    term.crossings = {s.segment};
    Goal goal;
    goal.segments = parent.step.preimage_segments;
    BackprojectionOptions bo;
    if (!s.band.empty())
      bo.early_firing.push_back({s.band, thicken(goal.segments, 2.0 * s.band_half_width + 1e-9 * scale_)});
    PlanStep proto;
    proto.stop = StopOn::kCrossing;
    proto.stop_surface = s.name;
    proto.expected_segments = goal.segments;
    backprojectAll(index, depth, term, goal, bo, proto, out);
    return;
  }
  const PolygonSet& pre = parent.step.preimage;
  // (a) Visual: cross a surface where its band lies in the preimage.
  if (vision_) {
    for (std::size_t i = 0; i < p_.surfaces.size(); ++i) {
      const CSpaceSurface& s = p_.surfaces[i];
      if (!s.in_view) continue;
      const PolygonSet inner = s.band_half_width > 0.0 ? pre.eroded(2.0 * s.band_half_width) : pre;
      std::vector<Segment> pieces;
      for (const Segment& piece : clipSegment(s.segment, inner))
        if ((piece.b - piece.a).norm() > 1e-9 * scale_) pieces.push_back(piece);
      if (pieces.empty()) continue;
      if (!fresh(key("cross", static_cast<int>(i), pieces, 0.0))) continue;
      Termination term;
      term.on = StopOn::kCrossing;
      term.crossings = {s.segment};
      Goal goal;
      goal.segments = pieces;
      BackprojectionOptions bo;
      if (!s.band.empty()) bo.early_firing.push_back({s.band, pre});
      PlanStep proto;
      proto.stop = StopOn::kCrossing;
      proto.stop_surface = s.name;
      proto.expected_segments = pieces;
      backprojectAll(index, depth, term, goal, bo, proto, out);
    }
    // (d) Type II along a surface into a contact this step succeeds from.
    if (force_) alongSurfaceNodes(index, depth, parent.good_contacts, out);
  }
  // (b) Force: contact on the edges this step succeeds from — any first contact, and,
  // for motions that start in contact, a contact whose sensed normal is that of the edge.
  if (force_ && !parent.good_contacts.empty()) {
    const std::vector<Segment>& pieces = parent.good_contacts;
    if (fresh(key("contact", -1, pieces, 0.0))) {
      Termination term;
      term.on = StopOn::kContact;
      Goal goal;
      goal.segments = pieces;
      PlanStep proto;
      proto.stop = StopOn::kContact;
      proto.expected_segments = pieces;
      backprojectAll(index, depth, term, goal, {}, proto, out);
    }
    std::vector<std::pair<double, std::vector<Segment>>> groups;  // by normal angle
    for (const Segment& piece : pieces) {
      const Vec2 n = rotateCcw90((piece.b - piece.a).normalized());
      const double a = std::atan2(n.y(), n.x());
      auto it = std::find_if(groups.begin(), groups.end(),
                             [&](const auto& g) { return std::abs(g.first - a) < 1e-6; });
      if (it == groups.end()) groups.push_back({a, {piece}});
      else it->second.push_back(piece);
    }
    for (const auto& [angle, segs] : groups) {
      if (groups.size() < 2) break;  // the same as any contact
      if (!fresh(key("normal", static_cast<int>(std::lround(angle * 1e6)), segs, 0.0))) continue;
      Termination term;
      term.on = StopOn::kContact;
      term.normal = Vec2(std::cos(angle), std::sin(angle));
      term.normal_error = p_.normal_error;
      term.normal_cone = p_.normal_error + 1e-6;
      Goal goal;
      goal.segments = segs;
      PlanStep proto;
      proto.stop = StopOn::kContact;
      proto.stop_normal = term.normal;
      proto.stop_normal_cone = term.normal_cone;
      proto.expected_segments = segs;
      backprojectAll(index, depth, term, goal, {}, proto, out);
    }
  }
  // (c) Position: the preimage eroded by 2ε, where the predicate is certain to fire.
  if (position_) {
    const PolygonSet region = p_.position_sensing > 0.0 ? pre.eroded(2.0 * p_.position_sensing) : pre;
    if (!region.empty() && fresh(key("region", -1, {}, region.area()))) {
      Termination term;
      term.on = StopOn::kRegion;
      Goal goal;
      goal.region = region;
      PlanStep proto;
      proto.stop = StopOn::kRegion;
      proto.stop_region = p_.position_sensing > 0.0 ? pre.eroded(p_.position_sensing) : pre;
      proto.expected_region = region;
      backprojectAll(index, depth, term, goal, {}, proto, out);
    }
  }
}

namespace {

bool segmentCovered(const Segment& s, const std::vector<Segment>& by, double tol) {
  for (const Segment& c : by)
    if (distanceToSegment(s.a, c) <= tol && distanceToSegment(s.b, c) <= tol) return true;
  return false;
}

bool boxInside(const Box& a, const Box& b, double tol) {
  return a.lo().x() >= b.lo().x() - tol && a.lo().y() >= b.lo().y() - tol &&
         a.hi().x() <= b.hi().x() + tol && a.hi().y() <= b.hi().y() + tol;
}

}  // namespace

bool Search::dominated(const Node& n, const std::vector<Node>& kept) const {
  if (n.step.action != PlanStep::Action::kMove) return false;  // 1-D nodes: by key only
  const double tol = 1e-9 * scale_;
  const Box box = n.step.preimage.boundingBox();
  const auto covers = [&](const Node& o) {
    if (o.step.action != PlanStep::Action::kMove || o.size < n.size) return false;
    if (!boxInside(box, o.step.preimage.boundingBox(), tol)) return false;
    for (const Segment& c : n.good_contacts)
      if (!segmentCovered(c, o.good_contacts, tol)) return false;
    return n.step.preimage.difference(o.step.preimage).empty();
  };
  for (const Node& o : nodes_)
    if (covers(o)) return true;
  for (const Node& o : kept)
    if (covers(o)) return true;
  return false;
}

Plan Search::run(const std::string& name) {
  t0_ = Clock::now();
  Plan plan;
  plan.scene = name;
  plan.sensing = sensing_;
  const auto finish = [&](PlanStatus st, std::string msg) {
    plan.status = st;
    plan.message = std::move(msg);
    plan.backprojections = backprojections_;
    plan.planning_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0_).count();
    return plan;
  };
  if (p_.start_ball.difference(p_.cspace.free()).area() > 0.0)
    return finish(PlanStatus::kInvalidStart,
                  "the start ball (centre " + format(p_.start) + ", radius " +
                      format(p_.start_radius) + ") is not wholly in free space");
  if (p_.goal_is_region && p_.goal.region.difference(p_.cspace.free()).area() > 0.0)
    return finish(PlanStatus::kInvalidGoal, "the goal region is not wholly in free space");
  if (p_.goal_is_region && !position_)
    return finish(PlanStatus::kInvalidGoal,
                  "a goal region can only be recognized with position sensing");

  // Level 1: the final step into the goal.
  std::vector<Node> level;
  try {
    if (p_.goal_is_region) {
      const PolygonSet region =
          p_.position_sensing > 0.0 ? p_.goal.region.eroded(2.0 * p_.position_sensing) : p_.goal.region;
      if (region.empty())
        return finish(PlanStatus::kInvalidGoal, "the goal region is narrower than 4ε");
      Termination term;
      term.on = StopOn::kRegion;
      Goal goal;
      goal.region = region;
      PlanStep proto;
      proto.stop = StopOn::kRegion;
      proto.stop_region = p_.position_sensing > 0.0 ? p_.goal.region.eroded(p_.position_sensing) : p_.goal.region;
      proto.expected_region = region;
      backprojectAll(-1, 1, term, goal, {}, proto, level);
    } else {
      if (!force_)
        return finish(PlanStatus::kInvalidGoal, "a goal edge can only be recognized with force sensing");
      for (const StopOn on : {StopOn::kStick, StopOn::kContact}) {
        Termination term;
        term.on = on;
        PlanStep proto;
        proto.stop = on;
        proto.expected_segments = p_.goal.segments;
        backprojectAll(-1, 1, term, p_.goal, {}, proto, level);
      }
      // Type II straight into the goal.
      if (vision_) alongSurfaceNodes(-1, 1, p_.goal.segments, level);
      // Goal-driven vision + force (paper §5): from contact on a surface the camera sees,
      // converge on the goal.
      if (vision_ && p_.camera) {
        std::vector<Segment> pieces;
        try {
          pieces = visionForceConvergence(p_);
        } catch (const InputError&) {
          pieces.clear();  // the goal is not in view: no such action
        }
        if (totalLength(pieces) > totalLength(p_.goal.segments) + 1e-9 * scale_) {
          Node n;
          n.step.action = PlanStep::Action::kVisualCompliant;
          n.step.stop = StopOn::kStick;
          n.step.expected_segments = p_.goal.segments;
          n.step.preimage_segments = pieces;
          n.step.velocity = Vec2::Zero();
          n.good_contacts = pieces;
          n.size = totalLength(pieces);
          level.push_back(std::move(n));
        }
      }
    }
  } catch (const InputError& e) {
    return finish(PlanStatus::kInvalidGoal, e.what());
  }

  for (int depth = 1;; ++depth) {
    plan.levels = depth;
    if (o_.progress) o_.progress(depth, level.size(), backprojections_);
    // A level cut short by the time budget proves nothing.
    const bool cut_short = timedOut();
    // Found? The largest preimage at this depth that contains the start ball.
    const Node* best = nullptr;
    for (const Node& n : level)
      if (n.step.action == PlanStep::Action::kMove && containsStart(n.step.preimage) &&
          (!best || n.size > best->size))
        best = &n;
    if (best) {
      plan.steps.push_back(best->step);
      for (int k = best->parent; k >= 0; k = nodes_[static_cast<std::size_t>(k)].parent)
        plan.steps.push_back(nodes_[static_cast<std::size_t>(k)].step);
      return finish(PlanStatus::kFound, "");
    }
    if (cut_short) return finish(PlanStatus::kTimeout, "the planning time budget ran out");
    if (level.empty())
      return finish(pruned_ ? PlanStatus::kStepLimit : PlanStatus::kInfeasible,
                    pruned_ ? "no plan found; the search was pruned (beam " +
                                  std::to_string(o_.beam) + ")"
                            : "no recognizable subgoal is left: no plan exists within the action set");
    if (depth >= max_steps_)
      return finish(PlanStatus::kStepLimit,
                    "no plan within " + std::to_string(max_steps_) + " steps");
    if (timedOut()) return finish(PlanStatus::kTimeout, "the planning time budget ran out");
    // Keep the largest preimages that no explored one dominates (a beam). A node is
    // dominated when an explored step's preimage contains its preimage and its contact
    // cells: whatever a previous step could achieve with it, it achieves with the other.
    std::stable_sort(level.begin(), level.end(),
                     [](const Node& a, const Node& b) { return a.size > b.size; });
    std::vector<Node> kept;
    for (Node& n : level) {
      if (dominated(n, kept)) continue;
      if (kept.size() >= static_cast<std::size_t>(o_.beam)) {
        pruned_ = true;
        break;
      }
      kept.push_back(std::move(n));
    }
    level = std::move(kept);
    if (level.empty())
      return finish(pruned_ ? PlanStatus::kStepLimit : PlanStatus::kInfeasible,
                    pruned_ ? "no plan found; the search was pruned (beam " +
                                  std::to_string(o_.beam) + ")"
                            : "every new preimage is contained in one already explored: no "
                              "plan exists within the action set");
    const std::size_t first = nodes_.size();
    for (Node& n : level) nodes_.push_back(std::move(n));
    level.clear();
    found_ = false;
    for (std::size_t i = first; i < nodes_.size() && !found_; ++i) {
      expand(static_cast<int>(i), level);
      if (timedOut()) return finish(PlanStatus::kTimeout, "the planning time budget ran out");
    }
  }
}

}  // namespace

Plan plan(const PlanningProblem& problem, const std::string& scene_name,
          const PlannerOptions& options) {
  if (!(std::isfinite(options.robust_margin_deg) && options.robust_margin_deg >= 0))
    throw InputError("planner option robust_margin_deg: expected a finite angle >= 0 degrees");
  PlanningProblem robust = problem;
  robust.motion.cone_half_angle =
      std::min(problem.motion.cone_half_angle + options.robust_margin_deg * kDeg,
               0.5 * std::numbers::pi - 1e-6);
  return Search(robust, options).run(scene_name);
}

namespace {

// Total length of segments, overlapping collinear pieces counted once.
double unionLength(const std::vector<Segment>& segs) {
  struct Piece {
    Vec2 n;
    double offset, lo, hi;
  };
  std::vector<Piece> pieces;
  for (const Segment& s : segs) {
    Vec2 t = (s.b - s.a).normalized();
    if (t.x() < 0 || (t.x() == 0 && t.y() < 0)) t = -t;
    const Vec2 n = rotateCcw90(t);
    double lo = s.a.dot(t), hi = s.b.dot(t);
    if (lo > hi) std::swap(lo, hi);
    pieces.push_back({n, s.a.dot(n), lo, hi});
  }
  std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) {
    if (std::abs(a.n.x() - b.n.x()) > 1e-9) return a.n.x() < b.n.x();
    if (std::abs(a.n.y() - b.n.y()) > 1e-9) return a.n.y() < b.n.y();
    if (std::abs(a.offset - b.offset) > 1e-9) return a.offset < b.offset;
    return a.lo < b.lo;
  });
  double total = 0.0;
  for (std::size_t i = 0; i < pieces.size();) {
    std::size_t j = i;
    double lo = pieces[i].lo, hi = pieces[i].hi;
    while (++j < pieces.size() && (pieces[j].n - pieces[i].n).norm() <= 1e-9 &&
           std::abs(pieces[j].offset - pieces[i].offset) <= 1e-9) {
      if (pieces[j].lo > hi) {
        total += hi - lo;
        lo = pieces[j].lo;
      }
      hi = std::max(hi, pieces[j].hi);
    }
    total += hi - lo;
    i = j;
  }
  return total;
}

}  // namespace

std::vector<Segment> visionForceConvergence(const PlanningProblem& p) {
  if (p.goal_is_region || p.goal.segments.empty())
    throw InputError("vision + force preimage: the scene needs an edge goal");
  if (!p.camera) throw InputError("vision + force preimage: the scene has no camera");
  const Camera2D& cam = *p.camera;
  const Segment g = p.goal.segments.front();
  const auto image = [&](const Vec2& q) -> std::optional<double> {
    const Vec2 P = q + p.p_hat;
    if (!cam.inFieldOfView(P)) return std::nullopt;
    const auto pr = cam.project(P);
    if (pr.status != ProjectionStatus::kOk) return std::nullopt;
    return pr.image.xi;
  };
  const auto goal_image = image(0.5 * (g.a + g.b));
  if (!goal_image) throw InputError("vision + force preimage: the goal is not in the camera's view");
  const double gi = *goal_image;
  const Box& b = p.cspace.bounds();
  const double scale = (b.hi() - b.lo()).norm();
  const double tol = 1e-9 * scale;

  // The goal's boundary edge and its neighbours (free side on the left, chained a → b).
  const std::vector<BoundaryEdge>& edges = p.cspace.boundaryEdges();
  const auto onEdge = [&](const Vec2& q, const BoundaryEdge& e) {
    const Vec2 d = e.b - e.a;
    const double t = (q - e.a).dot(d) / d.squaredNorm();
    return t >= -1e-12 && t <= 1 + 1e-12 && (q - (e.a + t * d)).norm() <= tol;
  };
  std::size_t e0 = edges.size();
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (edges[i].kind == BoundaryEdge::kObstacle && onEdge(g.a, edges[i]) && onEdge(g.b, edges[i])) e0 = i;
  if (e0 == edges.size()) throw InputError("vision + force preimage: the goal is not on a C-obstacle edge");
  const auto following = [&](std::size_t e, bool forward) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (i == e || edges[i].kind != BoundaryEdge::kObstacle) continue;
      if (forward ? (edges[i].a - edges[e].b).norm() <= tol : (edges[i].b - edges[e].a).norm() <= tol) return i;
    }
    return std::nullopt;
  };

  std::vector<Segment> converging{g};
  for (const bool forward : {true, false}) {
    // Walk away from the goal: each piece runs from `near` (toward G) to `far`.
    const Vec2 t0 = edges[e0].tangent;
    const bool g_forward = (g.b - g.a).dot(t0) > 0;
    Vec2 near = forward ? (g_forward ? g.b : g.a) : (g_forward ? g.a : g.b);
    std::size_t e = e0;
    double last = *image(near) - gi;
    for (int guard = 0; guard < 10000; ++guard) {
      const Vec2 far = forward ? edges[e].b : edges[e].a;
      // Keep the part of [near, far] in view with the image distance growing away from G.
      const auto ok = [&](const Vec2& q) {
        const auto x = image(q);
        if (!x) return false;
        const double d = *x - gi;
        return (d == 0.0 || last == 0.0 || (d > 0) == (last > 0)) && std::abs(d) >= std::abs(last) - 1e-15;
      };
      Vec2 end = far;
      bool cut = false;
      if (!ok(far)) {
        double lo = 0.0, hi = 1.0;  // ok at lo (near), not at hi
        for (int k = 0; k < 60; ++k) {
          const double mid = 0.5 * (lo + hi);
          (ok(near + mid * (far - near)) ? lo : hi) = mid;
        }
        end = near + lo * (far - near);
        cut = true;
      }
      if ((end - near).norm() > tol) converging.push_back(Segment{near, end});
      if (cut) break;
      last = *image(far) - gi;
      const auto next = following(e, forward);
      if (!next) break;
      // Across a concave corner only: free space on the left, a left turn walking forward.
      const Vec2 t_in = forward ? edges[e].tangent : Vec2(-edges[e].tangent);
      const Vec2 t_out = forward ? edges[*next].tangent : Vec2(-edges[*next].tangent);
      const double turn = cross2(t_in, t_out) * (forward ? 1.0 : -1.0);
      if (turn < -1e-12) break;  // convex: contact would be lost
      e = *next;
      near = far;
    }
  }

  return converging;
}

VisionForcePreimage visionForcePreimage(const PlanningProblem& p, const PlannerOptions& o) {
  const std::vector<Segment> converging = visionForceConvergence(p);
  const Box& b = p.cspace.bounds();
  const double tol = 1e-9 * (b.hi() - b.lo()).norm();
  // The compliant move: the direction with the largest sticking preimage.
  VisionForcePreimage out;
  double best = -1.0;
  Termination stick;
  stick.on = StopOn::kStick;
  BackprojectionOptions bo;
  bo.weak = false;
  // Every critical direction (no cap) besides the uniform ones.
  for (const Vec2& v : candidateDirections(p, p.goal.segments, o.uniform_directions,
                                           std::numeric_limits<std::size_t>::max())) {
    MotionModel mm = p.motion;
    mm.velocity = v;
    const Backprojection bp = backproject(p.cspace, mm, stick, p.goal, bo);
    const double area = bp.strong.area();
    if (area <= best) continue;
    best = area;
    out.velocity = mm.velocity;
    out.area_without = bp.strong;
    out.edges_without.clear();
    for (const BoundaryPiece& piece : bp.boundary)
      if (piece.good && (piece.segment.b - piece.segment.a).norm() > tol)
        out.edges_without.push_back(piece.segment);
  }
  out.edges_with = out.edges_without;
  out.edges_with.insert(out.edges_with.end(), converging.begin(), converging.end());
  out.length_without = unionLength(out.edges_without);
  out.length_with = unionLength(out.edges_with);
  // One guarded move with the same direction, ending in contact on a converging piece.
  Termination contact;
  contact.on = StopOn::kContact;
  Goal cg;
  cg.segments = converging;
  MotionModel mm = p.motion;
  mm.velocity = out.velocity;
  out.area_with = out.area_without.unionWith(backproject(p.cspace, mm, contact, cg, bo).strong);
  return out;
}

Plan plan(const Scene& scene, const PlannerOptions& options) {
  const PlanningProblem problem = makeProblem(scene);
  return plan(problem, scene.name, options);
}

}  // namespace viscon
