// Preimage back-chaining (LMT) with visual constraint surfaces as recognizable,
// frictionless, passable termination sets (paper §6, DESIGN §6): the search.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "planner_internal.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/segment_distance.h"
#include "viscon/planning/backprojection.h"
#include "viscon/planning/vision_force_preimage.h"

namespace viscon::planning_detail {

namespace {

struct Node {
  int parent = -1;  // the node whose preimage this step's terminal set lies in (next step)
  int depth = 1;    // steps from here to the goal
  PlanStep step;
  int surface = -1;  // kAlongSurface: the surface index
  double size = 0.0;
  // Contact-edge pieces from which this step succeeds (the edge cells of the strong
  // backprojection): where a previous step may end in contact.
  std::vector<Segment> good_contacts;
  // Contact vertices from which this step succeeds (a release may end at a single point).
  std::vector<Vec2> good_vertices;
  std::optional<Box> box;  // of the 2-D preimage (kMove)
  // kRelease: the widened lift-off sets whose union is the step's terminal region (made
  // by planStep, for a plan's steps only).
  std::vector<Polygon> release_widenings;
  // A backprojection whose closure does not contain the start: its closure cut, band cut,
  // rounding and good cells are applied only when keepNext() keeps it (finish), since at the
  // level that finds a plan no other node is ever used, and a node dominated by its
  // closure is dropped without them.
  struct Pending {
    std::vector<Polygon> cuts;
    std::vector<PolygonSet> bands;
    std::vector<BoundaryPiece> boundary;
    std::vector<Vec2> good_vertices;
  };
  std::shared_ptr<const Pending> pending;
};

// A region prepared for convexInsideAll: its bounding box grown a little (the set's
// rounded box may lie inside its exact one).
Box grownBox(const PolygonSet& r) {
  const Box b = r.boundingBox();
  return b.expanded(1e-9 * (1.0 + b.hi().norm() + b.lo().norm()));
}

struct RegionProbe {
  explicit RegionProbe(const PolygonSet& r) : region(r), box(grownBox(r)) {}
  const PolygonSet& region;
  Box box;
};

// For each closed convex polygon: does it lie in the closed region? A quick box test, then
// the exact one (PolygonSet::containsConvex).
std::vector<char> convexInsideAll(const std::vector<const Polygon*>& ws, const RegionProbe& r) {
  std::vector<char> out(ws.size(), 0);
  std::vector<const Polygon*> boxed;
  std::vector<std::size_t> owner;
  for (std::size_t i = 0; i < ws.size(); ++i) {
    bool in = true;
    for (const Vec2& v : ws[i]->vertices()) in = in && r.box.locate(v) != Containment::kOutside;
    if (!in) continue;
    boxed.push_back(ws[i]);
    owner.push_back(i);
  }
  const std::vector<char> inside = r.region.containsConvex(boxed);
  for (std::size_t j = 0; j < boxed.size(); ++j) out[owner[j]] = inside[j];
  return out;
}

class Search {
 public:
  Search(const PlanningProblem& p, const PlannerOptions& o)
      : p_(p), o_(o), start_polygon_(p.start_ball.polygons().front().outer()) {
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
    // A crossing step starts outside each band and off its boundary (at the band's near
    // end the shifted firing lines do not reach), so preimages leave out the band grown by
    // the closure margin.
    for (const CSpaceSurface& s : p.surfaces)
      if (!s.band.empty()) grown_bands_.emplace(&s.band.impl(), s.band.dilated(kClosureMargin * scale_, 8));
  }

  Plan run(const std::string& name);

 private:
  using Clock = std::chrono::steady_clock;
  bool timedOut() const {
    return std::chrono::duration<double>(Clock::now() - t0_).count() > o_.timeout_s;
  }
  std::vector<Vec2> directions(const std::vector<Segment>& goals, const Vec2& target) const;
  Vec2 centre(const Goal& goal) const;
  void backprojectAll(int parent, int depth, const Termination& term, const Goal& goal,
                      const BackprojectionOptions& bo, PlanStep proto, std::vector<Node>& out);
  std::optional<BackprojectionSetup> setup(const Termination& term, const Goal& goal,
                                           const BackprojectionOptions& bo) const;
  void backprojectOne(int parent, int depth, const BackprojectionSetup& prepared,
                      const BackprojectionOptions& bo, const PlanStep& proto, const Vec2& d,
                      std::vector<Node>& out);
  void goodCells(const Node::Pending& b, Node& n) const;
  std::vector<Segment> candidateContacts(const Node::Pending& b) const;
  bool finish(Node& n) const;
  // A level is expanded in two passes over its nodes: first the steps that end on a visual
  // constraint surface (a crossing, or Type II along one; the crossings' directions round
  // robin over all the level's crossing subgoals), then the force and position steps. The
  // set of steps tried is the same; a level that finds a plan stops at its first preimage
  // containing the start, and crossings, whose preimages are wide (a surface is passable
  // and recognized from either side), usually find it soonest.
  enum class Phase { kVisual, kOther };
  // A subgoal whose directions are tried later (the visual pass, round robin).
  struct Subgoal {
    int parent, depth;
    Termination term;
    Goal goal;
    BackprojectionOptions bo;
    PlanStep proto;
    std::optional<BackprojectionSetup> prepared;
  };
  std::vector<Subgoal>* deferred_ = nullptr;  // set: backprojectAll defers to it
  void backprojectRoundRobin(std::vector<Subgoal>& subgoals, std::vector<Node>& out);
  void expand(int index, Phase phase, std::vector<Node>& out);
  void expandOther(int index, std::vector<Node>& out);
  void releaseNodes(int index, std::vector<Node>& out);
  void positionNodes(int parent, int depth, const PolygonSet& region_goal, std::vector<Node>& out);
  PlanStep planStep(const Node& n) const;
  void forceNodes(int index, std::vector<Node>& out);
  std::vector<Segment> alongSurface(std::size_t i, bool toward,
                                   const std::vector<Segment>& contacts) const;
  void alongSurfaceNodes(int parent, int depth, const std::vector<Segment>& contacts,
                         std::vector<Node>& out);
  bool containsStart(const PolygonSet& pre) const {
    const Polygon* ball = &start_polygon_;
    return !pre.empty() && pre.containsConvex({&ball, 1}).front();
  }
  bool fresh(const std::string& key) { return seen_.insert(key).second; }
  // Boundary subgoals already backprojected, per kind: a new goal that one of them contains
  // gives backprojections contained in theirs (the strong set and its good cells are
  // monotone in G), found at the same or a smaller depth, so it is skipped (sound).
  struct BoundaryGoal {
    std::vector<Segment> runs;  // maximal collinear runs of the goal's segments
    std::vector<Vec2> points;
  };
  bool subsumed(const std::string& kind, const Goal& goal);
  // Position subgoals: the preimages whose subgoal was backprojected (in level order, so at
  // the same or a smaller depth). One contained in them has a subgoal contained in theirs
  // (erosion is monotone), whose backprojections theirs contain: skipped (sound).
  std::vector<std::size_t> region_parents_;  // nodes_ indices
  bool regionSubsumed(int index);
  struct ReleaseCandidate {
    std::size_t direction;  // index into the directions
    Segment piece;          // a contact piece, or the point piece.a when `vertex`
    bool vertex;
    Polygon widening;
    std::size_t source;     // which piece or vertex of the parent (contacts first)
  };
  std::vector<ReleaseCandidate> releaseCandidates(const Node& parent,
                                                  const std::vector<Vec2>& dirs) const;
  // The C-obstacle edges through a boundary point q: one edge, or a corner of two.
  struct BoundaryCorner {
    std::size_t edges = 0;
    const BoundaryEdge* in = nullptr;   // the edge (ending at q, at a corner)
    const BoundaryEdge* out = nullptr;  // the edge starting at q, at a corner
  };
  BoundaryCorner cornerAt(const Vec2& q) const;
  // Does the direction u at the corner's point point into free space (or along the
  // boundary)?
  static bool leavesInto(const BoundaryCorner& c, const Vec2& u);
  std::vector<char> widenedInside(const std::vector<ReleaseCandidate>& cands,
                                  const std::vector<Vec2>& dirs, const RegionProbe& r) const;
  std::map<std::string, std::vector<BoundaryGoal>> boundary_goals_;
  bool dominated(const Node& n) const;
  std::optional<std::pair<PlanStatus, std::string>> invalidStartOrGoal() const;
  void firstLevel(std::vector<Node>& level);
  const Node* best(const std::vector<Node>& level) const;
  // A level's nodes, kept lazily: the expansion keeps (dominance, finishing) each as it
  // reaches it, in order, so at the level that finds a plan the nodes after the one that
  // finds it are never finished. What is kept is the same as keeping them all first.
  struct Candidates {
    std::vector<Node> nodes;  // largest (closure) first
    std::size_t next = 0;     // the first not yet considered
    std::size_t first = 0;    // nodes_ index of the level's first kept node
  };
  static std::vector<Node> ordered(std::vector<Node> level);
  bool keepNext(Candidates& c);
  void expandLevel(Phase phase, Candidates& c, std::vector<Node>& out);
  std::string prunedMessage() const;

  const PlanningProblem& p_;
  const PlannerOptions& o_;
  std::vector<Sensing> sensing_;
  int max_steps_ = 8;
  bool vision_ = false, position_ = false, force_ = false;
  double scale_ = 1.0;
  std::map<const PolygonSet::Impl*, PolygonSet> grown_bands_;  // by the band's representation
  Polygon start_polygon_;  // the start ball (convex, counter-clockwise)
  Clock::time_point t0_;
  std::vector<Node> nodes_;
  std::set<std::string> seen_;
  std::size_t backprojections_ = 0;
  bool pruned_ = false;
  bool found_ = false;  // a preimage of the level being built contains the start
};

// The boundary of a set as segments, ring by ring (for its key).
std::vector<Segment> ringEdges(const PolygonSet& set) {
  std::vector<Segment> out;
  const auto ring = [&](const Polygon& r) {
    for (std::size_t i = 0; i < r.size(); ++i) out.push_back({r.vertex(i), r.vertex(i + 1)});
  };
  for (const PolygonWithHoles& p : set.polygons()) {
    ring(p.outer());
    for (const Polygon& h : p.holes()) ring(h);
  }
  return out;
}

// A release candidate's lift-off points: the point, or the piece's two ends.
std::vector<Vec2> liftOffPoints(const Segment& piece, bool vertex) {
  if (vertex) return {piece.a};
  return {piece.a, piece.b};
}

bool sameGoal(const Goal& a, const Goal& b) {
  const auto same = [](const Segment& x, const Segment& y) { return x.a == y.a && x.b == y.b; };
  return a.closed == b.closed && a.points == b.points &&
         std::equal(a.segments.begin(), a.segments.end(), b.segments.begin(), b.segments.end(), same);
}

// A subgoal's key: its kind and its pieces' coordinates, to the last bit (17 digits), so that
// two subgoals share a key only when they are the same (a key by area alone would merge a
// region with its mirror image).
std::string key(const char* kind, int surface, const std::vector<Segment>& segs, double area) {
  std::ostringstream k;
  k.precision(17);
  k << kind << ':' << surface << ':' << area;
  for (const Segment& s : segs) k << ';' << s.a.x() << ',' << s.a.y() << ',' << s.b.x() << ',' << s.b.y();
  return k.str();
}

// The candidate directions, those nearest the bearing from the start to the goal first: the
// level that finds a plan stops at its first preimage containing the start ball, so the
// order decides how soon (the set tried, and so every proof, is the same).
std::vector<Vec2> Search::directions(const std::vector<Segment>& goals, const Vec2& target) const {
  std::vector<Vec2> dirs = candidateDirections(
      p_, goals, o_.uniform_directions, static_cast<std::size_t>(std::max(0, o_.critical_directions)));
  const Vec2 aim = target - p_.start;
  if (aim.norm() <= 1e-12 * scale_) return dirs;
  const Vec2 u = aim.normalized();
  std::stable_sort(dirs.begin(), dirs.end(),
                   [&](const Vec2& a, const Vec2& b) { return a.dot(u) > b.dot(u); });
  return dirs;
}

Vec2 Search::centre(const Goal& goal) const {
  Vec2 sum = Vec2::Zero();
  double n = 0;
  for (const Segment& s : goal.segments) sum += s.a + s.b, n += 2;
  for (const Vec2& q : goal.points) sum += q, n += 1;
  if (n == 0 && !goal.region.empty()) {
    const Box b = goal.region.boundingBox();
    return 0.5 * (b.lo() + b.hi());
  }
  return n > 0 ? Vec2(sum / n) : p_.start;
}

// The goal's first arrangement, built once for all the directions tried
// (BackprojectionSetup); nullopt when the time budget ran out while building it.
std::optional<BackprojectionSetup> Search::setup(const Termination& term, const Goal& goal,
                                                 const BackprojectionOptions& bo) const {
  BackprojectionOptions opts = bo;
  opts.weak = false;
  // Reported preimages are closed sets of points that all succeed (DESIGN: plans are
  // checked point by point), so the bad cells on the good faces' closure are left out.
  opts.closure_margin = kClosureMargin * scale_;
  opts.defer_closure_cut = true;  // applied by finish()
  opts.deadline = t0_ + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(o_.timeout_s));
  try {
    return BackprojectionSetup(p_.cspace, term, goal, opts);
  } catch (const BackprojectionCancelled&) {
    return std::nullopt;  // timedOut() says so from here on
  }
}

void Search::backprojectAll(int parent, int depth, const Termination& term, const Goal& goal,
                            const BackprojectionOptions& bo, PlanStep proto,
                            std::vector<Node>& out) {
  if (deferred_) {
    deferred_->push_back({parent, depth, term, goal, bo, std::move(proto), std::nullopt});
    return;
  }
  std::optional<BackprojectionSetup> prepared;
  for (const Vec2& d : directions(goal.segments, centre(goal))) {
    if (timedOut() || found_) return;
    if (!prepared && !(prepared = setup(term, goal, bo))) return;
    backprojectOne(parent, depth, *prepared, bo, proto, d, out);
  }
}

// The t-interval of the line a + t·d (t in [0, 1]) within distance rho of the segment
// [e0, e1]: the distance is convex in t, so its sublevel set is the hull of the parts near
// either end point and beside the segment.
std::optional<std::pair<double, double>> nearInterval(const Vec2& a, const Vec2& d, const Vec2& e0,
                                                      const Vec2& e1, double rho) {
  double lo = 2.0, hi = -1.0;
  const auto add = [&](double t0, double t1) {
    t0 = std::max(t0, 0.0), t1 = std::min(t1, 1.0);
    if (t0 <= t1) lo = std::min(lo, t0), hi = std::max(hi, t1);
  };
  const double dd = d.squaredNorm();
  for (const Vec2& c : {e0, e1}) {  // |a + t d − c| ≤ rho
    const Vec2 w = a - c;
    const double b = w.dot(d) / dd, disc = b * b - (w.squaredNorm() - rho * rho) / dd;
    if (disc >= 0.0) add(-b - std::sqrt(disc), -b + std::sqrt(disc));
  }
  const Vec2 e = e1 - e0;
  const double len = e.norm();
  if (len > 0.0) {  // beside the segment: 0 ≤ projection ≤ len and |offset| ≤ rho
    const Vec2 u = e / len, n(-u.y(), u.x());
    const double o0 = (a - e0).dot(n), o1 = d.dot(n), p0 = (a - e0).dot(u), p1 = d.dot(u);
    double t0 = 0.0, t1 = 1.0;
    const auto within = [&](double c0, double c1, double from, double to) {
      if (c1 == 0.0) {
        if (c0 < from || c0 > to) t0 = 1.0, t1 = 0.0;
        return;
      }
      double x = (from - c0) / c1, y = (to - c0) / c1;
      if (x > y) std::swap(x, y);
      t0 = std::max(t0, x), t1 = std::min(t1, y);
    };
    within(o0, o1, -rho, rho);
    within(p0, p1, 0.0, len);
    add(t0, t1);
  }
  if (lo > hi) return std::nullopt;
  return std::make_pair(lo, hi);
}

// The parts of `piece` in P ⊖ r (the points whose disc of radius r lies in P): its exact
// clip to P less the parts within r + slack of P's boundary (P's vertices are doubles, as
// a reported preimage's are; slack covers the rounding of this arithmetic). Much cheaper
// than the Minkowski erosion.
std::vector<Segment> inErosion(const PolygonSet& pre, const Segment& piece, double r, double slack) {
  const Vec2 a = piece.a, d = piece.b - piece.a;
  const double dd = d.squaredNorm();
  std::vector<Segment> out;
  if (dd == 0.0) return out;
  std::vector<std::pair<double, double>> near;
  const auto nearRing = [&](const Polygon& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k)
      if (auto iv = nearInterval(a, d, ring.vertex(k), ring.vertex(k + 1), r + slack)) near.push_back(*iv);
  };
  if (r > 0.0)
    for (const PolygonWithHoles& p : pre.polygons()) {
      nearRing(p.outer());
      for (const Polygon& h : p.holes()) nearRing(h);
    }
  std::sort(near.begin(), near.end());
  for (const auto& [qa, qb] : pre.clipSegment(piece.a, piece.b)) {
    double t = (qa - a).dot(d) / dd;
    const double end = (qb - a).dot(d) / dd;
    Vec2 from = qa;  // the clip's own ends where nothing near the boundary is cut off
    for (const auto& [lo, hi] : near) {
      if (hi <= t) continue;
      if (lo >= end) break;
      if (lo > t) out.push_back({from, a + lo * d});
      if (hi > t) t = hi, from = a + hi * d;
    }
    if (t < end) out.push_back({from, qb});
  }
  return out;
}

// The deferred subgoals' directions round robin: every subgoal's best direction (nearest
// the bearing from the start) first, then every second best, and so on, so that a level
// stops at the first preimage containing the start after trying few directions of each
// subgoal rather than all directions of the first ones. The same backprojections when none
// contains the start.
void Search::backprojectRoundRobin(std::vector<Subgoal>& subgoals, std::vector<Node>& out) {
  std::vector<std::vector<Vec2>> dirs;
  std::size_t most = 0;
  for (const Subgoal& g : subgoals) {
    dirs.push_back(directions(g.goal.segments, centre(g.goal)));
    most = std::max(most, dirs.back().size());
  }
  std::vector<char> failed(subgoals.size(), 0);  // its setup ran out of time
  for (std::size_t k = 0; k < most; ++k)
    for (std::size_t j = 0; j < subgoals.size(); ++j) {
      if (timedOut() || found_) return;
      Subgoal& g = subgoals[j];
      if (k >= dirs[j].size() || failed[j]) continue;
      if (!g.prepared && !(g.prepared = setup(g.term, g.goal, g.bo))) {
        failed[j] = 1;
        continue;
      }
      backprojectOne(g.parent, g.depth, *g.prepared, g.bo, g.proto, dirs[j][k], out);
    }
}

void Search::backprojectOne(int parent, int depth, const BackprojectionSetup& prepared,
                            const BackprojectionOptions& bo, const PlanStep& proto,
                            const Vec2& d, std::vector<Node>& out) {
  MotionModel m = p_.motion;
  m.velocity = d;
  Backprojection b;
  try {
    b = prepared.backproject(m);
  } catch (const BackprojectionCancelled&) {
    return;  // the time budget ran out inside it: timedOut() says so from here on
  }
  ++backprojections_;
  if (b.strong.empty()) return;
  Node n;
  n.parent = parent;
  n.depth = depth;
  n.step = proto;
  n.step.velocity = d;
  n.step.preimage = b.strong;
  auto pending = std::make_shared<Node::Pending>();
  pending->cuts = std::move(b.closure_cuts);
  // A crossing step cannot start inside the resolution band: with the image error placing
  // the firing line behind the robot, it would never see the crossing.
  if (proto.stop == StopOn::kCrossing)
    for (const EarlyFiringZone& z : bo.early_firing) pending->bands.push_back(z.zone);
  pending->boundary = std::move(b.boundary);
  pending->good_vertices = std::move(b.good_vertices);
  n.pending = std::move(pending);
  // The closure contains the reported preimage: where it misses the start, so does the
  // preimage, and the rest waits until the level is kept.
  if (containsStart(n.step.preimage)) {
    if (!finish(n)) return;
    if (containsStart(n.step.preimage)) found_ = true;
  }
  out.push_back(std::move(n));
}

// The reported preimage of a node from backprojectOne: the closure less the margin's cuts
// and the grown bands, in doubles, with its good cells. False where nothing is left.
bool Search::finish(Node& n) const {
  if (!n.pending) return true;
  const Node::Pending& p = *n.pending;
  PolygonSet pre = withoutClosureCuts(n.step.preimage, p.cuts);
  for (const PolygonSet& z : p.bands) {
    const auto grown = grown_bands_.find(&z.impl());
    pre = pre.difference(grown != grown_bands_.end() ? grown->second : z);
  }
  if (pre.empty()) return false;
  // The preimage as the plan reports it (vertices in doubles): what is checked, chained
  // and backprojected next.
  n.step.preimage = pre.roundedToDoubles();
  if (n.step.preimage.empty()) return false;
  n.size = n.step.preimage.area();
  if (n.size <= 1e-12 * scale_ * scale_) return false;
  n.box = n.step.preimage.boundingBox();
  goodCells(p, n);
  n.pending.reset();
  return true;
}

// Where a previous step may end in contact: the good pieces and vertices of the
// backprojection that lie outside the bands and in the node's (closed) reported preimage,
// so that a terminal set made of them lies in it.
// The good contact pieces of a backprojection outside its bands: the node's good contacts
// are these, or pieces of them, that lie in its reported preimage.
std::vector<Segment> Search::candidateContacts(const Node::Pending& b) const {
  std::vector<Segment> good;
  for (const BoundaryPiece& piece : b.boundary) {
    if (!piece.good || (piece.segment.b - piece.segment.a).norm() <= 1e-9 * scale_) continue;
    const bool outside = std::all_of(b.bands.begin(), b.bands.end(), [&](const PolygonSet& z) {
      return z.classifySegment(piece.segment.a, piece.segment.b) == SegmentPlacement::kOutside;
    });
    if (outside) good.push_back(piece.segment);
  }
  return good;
}

void Search::goodCells(const Node::Pending& b, Node& n) const {
  const std::vector<PolygonSet>& bands = b.bands;
  std::vector<Segment> good = candidateContacts(b);
  std::vector<std::pair<Vec2, Vec2>> ends;
  for (const Segment& g : good) ends.emplace_back(g.a, g.b);
  // The preimage leaves out the points near bad cells (closure_margin), so a good piece that
  // ends at a bad vertex, or beside a bad edge at an acute corner, reaches out of it: such a
  // piece is kept shortened at both ends, by growing multiples of the margin.
  std::vector<SegmentPlacement> placed = n.step.preimage.classifySegments(ends);
  const double margin = kClosureMargin * scale_;
  for (double cut = 2.0 * margin; cut <= 2e4 * margin; cut *= 10.0) {
    std::vector<std::size_t> retry;
    std::vector<std::pair<Vec2, Vec2>> shorter;
    for (std::size_t i = 0; i < good.size(); ++i) {
      if (placed[i] != SegmentPlacement::kCrosses) continue;
      const Vec2 d = good[i].b - good[i].a;
      const double len = d.norm();
      if (len <= 4.0 * cut) continue;
      const Vec2 from = good[i].a + (cut / len) * d, to = good[i].b - (cut / len) * d;
      retry.push_back(i);
      shorter.emplace_back(from, to);
    }
    if (retry.empty()) break;
    const std::vector<SegmentPlacement> again = n.step.preimage.classifySegments(shorter);
    for (std::size_t k = 0; k < retry.size(); ++k) {
      if (again[k] == SegmentPlacement::kCrosses) continue;
      placed[retry[k]] = again[k];
      if (again[k] == SegmentPlacement::kInside) good[retry[k]] = {shorter[k].first, shorter[k].second};
    }
  }
  for (std::size_t i = 0; i < good.size(); ++i)
    if (placed[i] == SegmentPlacement::kInside) n.good_contacts.push_back(good[i]);
  std::vector<Vec2> vertices;
  for (const Vec2& v : b.good_vertices)
    if (std::all_of(bands.begin(), bands.end(), [&](const PolygonSet& z) {
          return z.locate(v) == Containment::kOutside;
        }))
      vertices.push_back(v);
  const std::vector<Containment> where = n.step.preimage.locateAll(vertices);
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (where[i] != Containment::kOutside) n.good_vertices.push_back(vertices[i]);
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
  // The preimage lies along the pieces the crossing arrangements insert, which end a little
  // before a blocking obstacle (planning_problem.cpp): a subset, as a preimage may be.
  const double t_end = (s.pieces.back().b - a).dot(d) / d.squaredNorm();
  std::vector<Segment> out;
  for (auto [t0, t1] : keep) {
    t1 = std::min(t1, t_end);
    if ((t1 - t0) * d.norm() > 1e-9 * scale_) out.push_back(Segment{a + t0 * d, a + t1 * d});
  }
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

void Search::expand(int index, Phase phase, std::vector<Node>& out) {
  const Node parent = nodes_[static_cast<std::size_t>(index)];
  const int depth = parent.depth + 1;
  if (phase == Phase::kOther) {
    expandOther(index, out);
    return;
  }
  if (parent.step.action == PlanStep::Action::kAlongSurface) {
    // Reach the surface at its 1-D preimage: a guarded move terminated by the crossing.
    const CSpaceSurface& s = p_.surfaces[static_cast<std::size_t>(parent.surface)];
    if (!fresh(key("cross1d", parent.surface, parent.step.preimage_segments, 0.0))) return;
    Termination term;
    term.on = StopOn::kCrossing;
    term.crossings = s.pieces;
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
      std::vector<Segment> pieces;
      for (const Segment& piece : s.pieces)
        for (const Segment& q : inErosion(pre, piece, 2.0 * s.band_half_width, 1e-9 * scale_))
          if ((q.b - q.a).norm() > 1e-9 * scale_) pieces.push_back(q);
      if (pieces.empty()) continue;
      if (!fresh(key("cross", static_cast<int>(i), pieces, 0.0))) continue;
      Termination term;
      term.on = StopOn::kCrossing;
      term.crossings = s.pieces;
      Goal goal;
      goal.segments = pieces;
      BackprojectionOptions bo;
      // Only the preimage's part in the band decides whether an early firing is allowed, so
      // the arrangement gets that part's boundary (and rays) instead of the whole preimage's.
      if (!s.band.empty()) bo.early_firing.push_back({s.band, pre.intersection(s.band)});
      PlanStep proto;
      proto.stop = StopOn::kCrossing;
      proto.stop_surface = s.name;
      proto.expected_segments = pieces;
      backprojectAll(index, depth, term, goal, bo, proto, out);
    }
    // (d) Type II along a surface into a contact this step succeeds from.
    if (force_) alongSurfaceNodes(index, depth, parent.good_contacts, out);
  }
}

void Search::expandOther(int index, std::vector<Node>& out) {
  const Node& parent = nodes_[static_cast<std::size_t>(index)];
  if (parent.step.action == PlanStep::Action::kAlongSurface) return;
  const PolygonSet& pre = parent.step.preimage;
  const int depth = parent.depth + 1;
  if (force_) forceNodes(index, out);
  if (force_) releaseNodes(index, out);
  // (c) Position: Q = P ⊖ ε is watched; the predicate is certain to fire in Q ⊖ ε.
  if (position_ && !regionSubsumed(index)) {
    const PolygonSet goal = positionGoal(pre, p_.position_sensing);
    if (!goal.empty() && fresh(key("region", -1, ringEdges(goal), 0.0))) positionNodes(index, depth, goal, out);
  }
}

  // (b) Force: contact on the edges this step succeeds from — any first contact, and,
  // for motions that start in contact, a contact whose sensed normal is that of the edge.
void Search::forceNodes(int index, std::vector<Node>& out) {
  const Node& parent = nodes_[static_cast<std::size_t>(index)];
  const int depth = parent.depth + 1;
  if (!parent.good_contacts.empty()) {
    const std::vector<Segment>& pieces = parent.good_contacts;
    // Any first contact, and sticking (a compliant move that slides until it sticks there).
    for (const StopOn on : {StopOn::kContact, StopOn::kStick}) {
      Termination term;
      term.on = on;
      Goal goal;
      goal.segments = pieces;
      goal.closed = false;  // a piece's end vertex is in G only when it succeeds itself
      goal.points = parent.good_vertices;
      if (subsumed(on == StopOn::kStick ? "stick" : "contact", goal)) continue;
      PlanStep proto;
      proto.stop = on;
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
      Termination term;
      term.on = StopOn::kContact;
      term.normal = Vec2(std::cos(angle), std::sin(angle));
      term.normal_error = p_.normal_error;
      term.normal_cone = p_.normal_error + 1e-6;
      Goal goal;
      goal.segments = segs;
      goal.closed = false;
      if (subsumed("normal " + std::to_string(std::lround(angle * 1e6)), goal)) continue;
      PlanStep proto;
      proto.stop = StopOn::kContact;
      proto.stop_normal = term.normal;
      proto.stop_normal_cone = term.normal_cone;
      proto.expected_segments = segs;
      backprojectAll(index, depth, term, goal, {}, proto, out);
    }
  }
}

// (e) Release: contact lost where this step succeeds from. The goal is the good contact
// pieces and vertices of P whose lift-off set, widened by the physical robot's travel
// during its force filter's delay (the cone's directions, up to kReleaseTravelFraction of
// the diagonal), lies in P and in the closure of free space.
void Search::releaseNodes(int index, std::vector<Node>& out) {
  const Node& parent = nodes_[static_cast<std::size_t>(index)];
  if (parent.step.action != PlanStep::Action::kMove) return;
  if (parent.good_contacts.empty() && parent.good_vertices.empty()) return;
  std::vector<Segment> id = parent.good_contacts;
  for (const Vec2& v : parent.good_vertices) id.push_back(Segment{v, v});
  if (!fresh(key("release", -1, id, 0.0))) return;
  Goal all;
  all.segments = parent.good_contacts;
  all.points = parent.good_vertices;
  const std::vector<Vec2> dirs = directions(parent.good_contacts, centre(all));
  std::vector<ReleaseCandidate> cands = releaseCandidates(parent, dirs);
  // The widening in P, exactly, batched (P lies in free space: so does a widening in it).
  const std::vector<char> in_pre = widenedInside(cands, dirs, RegionProbe(parent.step.preimage));
  const double tol = 1e-9 * scale_;
  Termination term;
  term.on = StopOn::kRelease;
  std::size_t i = 0;  // candidates come by direction
  std::optional<BackprojectionSetup> prepared;
  Goal prepared_goal;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    if (timedOut() || found_) return;
    Goal goal;
    goal.closed = false;
    std::vector<Polygon> widened;
    for (; i < cands.size() && cands[i].direction == k; ++i) {
      const ReleaseCandidate& c = cands[i];
      if (!in_pre[i]) continue;
      if (c.vertex) {
        bool covered = false;
        for (const Segment& g : goal.segments) covered = covered || distanceToSegment(c.piece.a, g) <= tol;
        if (covered) continue;
        goal.points.push_back(c.piece.a);
      } else {
        goal.segments.push_back(c.piece);
      }
      widened.push_back(c.widening);
    }
    if (goal.segments.empty() && goal.points.empty()) continue;
    if (subsumed("release " + format(dirs[k]), goal)) continue;
    PlanStep proto;
    proto.stop = StopOn::kRelease;
    proto.stop_travel = kReleaseTravelFraction * scale_;
    const std::size_t before = out.size();
    // Neighbouring directions often lift off the same pieces: one set-up serves them.
    if (!prepared || !sameGoal(prepared_goal, goal)) {
      prepared = setup(term, goal, {});
      prepared_goal = goal;
    }
    if (prepared) backprojectOne(index, parent.depth + 1, *prepared, {}, proto, dirs[k], out);
    if (out.size() > before) out.back().release_widenings = std::move(widened);
  }
}

// The lift-off pieces and vertices of P, per direction, that pass the quick necessary test
// (the cone's boundaries leave the boundary there), with their widenings. Segments come
// before vertices for each direction (a vertex on a kept piece is redundant).
std::vector<Search::ReleaseCandidate> Search::releaseCandidates(const Node& parent,
                                                                const std::vector<Vec2>& dirs) const {
  const double theta = p_.motion.cone_half_angle, travel = kReleaseTravelFraction * scale_;
  std::vector<ReleaseCandidate> out;
  const auto add = [&](std::size_t k, const Segment& piece, bool vertex, std::size_t source) {
    Polygon widening = releaseWidening(liftOffPoints(piece, vertex), dirs[k], theta, travel);
    out.push_back({k, piece, vertex, std::move(widening), source});
  };
  std::vector<BoundaryCorner> corners;
  for (const Vec2& v : parent.good_vertices) corners.push_back(cornerAt(v));
  const std::size_t contacts = parent.good_contacts.size();
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    const Vec2 dl = rotated(dirs[k], theta), dr = rotated(dirs[k], -theta);
    for (std::size_t i = 0; i < contacts; ++i) {
      const Segment& c = parent.good_contacts[i];
      const Vec2 n = rotateCcw90((c.b - c.a).normalized());  // free space on the left
      if (dl.dot(n) >= -1e-12 && dr.dot(n) >= -1e-12) add(k, c, false, i);
    }
    for (std::size_t i = 0; i < corners.size(); ++i)
      if (leavesInto(corners[i], dl) && leavesInto(corners[i], dr))
        add(k, Segment{parent.good_vertices[i], parent.good_vertices[i]}, true, contacts + i);
  }
  return out;
}

// Whether each candidate's widening lies in the region: one test of a piece's fan over all
// its directions stands for theirs when the fan lies in it; where it does not, the fans of
// the two halves of its directions (in angle) are tried, twice more, and what is left is
// tested one by one. Each round's tests are batched.
std::vector<char> Search::widenedInside(const std::vector<ReleaseCandidate>& cands,
                                        const std::vector<Vec2>& dirs, const RegionProbe& r) const {
  const double theta = p_.motion.cone_half_angle, travel = kReleaseTravelFraction * scale_;
  std::map<std::size_t, std::vector<std::size_t>> by_source;
  for (std::size_t i = 0; i < cands.size(); ++i) by_source[cands[i].source].push_back(i);
  std::vector<std::vector<std::size_t>> ranges;  // a piece's candidates, by angle
  for (auto& [source, members] : by_source) {
    if (members.size() < 2) continue;
    const Vec2 ref = dirs[cands[members.front()].direction];
    const auto angle = [&](std::size_t i) {
      const Vec2& d = dirs[cands[i].direction];
      return std::atan2(cross2(ref, d), ref.dot(d));
    };
    std::sort(members.begin(), members.end(),
              [&](std::size_t x, std::size_t y) { return angle(x) < angle(y); });
    ranges.push_back(members);
  }
  const auto halve = [](const std::vector<std::size_t>& m, std::vector<std::vector<std::size_t>>& to) {
    const auto mid = m.begin() + static_cast<std::ptrdiff_t>(m.size() / 2);
    to.emplace_back(m.begin(), mid);
    to.emplace_back(mid, m.end());
  };
  std::vector<char> out(cands.size(), 0);
  for (int round = 0; round < 3 && !ranges.empty(); ++round) {
    std::vector<Polygon> fans;
    std::vector<std::vector<std::size_t>> tested, next;
    for (std::vector<std::size_t>& m : ranges) {
      const ReleaseCandidate& c = cands[m.front()];
      std::vector<Vec2> ds;
      for (const std::size_t i : m) ds.push_back(dirs[cands[i].direction]);
      const std::vector<Vec2> pts = liftOffPoints(c.piece, c.vertex);
      if (std::optional<Polygon> fan = releaseFan(pts, ds, theta, travel)) {
        fans.push_back(std::move(*fan));
        tested.push_back(std::move(m));
      } else if (m.size() >= 4) {
        halve(m, next);
      }
    }
    std::vector<const Polygon*> fan_ptrs;
    for (const Polygon& f : fans) fan_ptrs.push_back(&f);
    const std::vector<char> fan_in = convexInsideAll(fan_ptrs, r);
    for (std::size_t j = 0; j < fans.size(); ++j) {
      const std::vector<std::size_t>& m = tested[j];
      if (fan_in[j]) {
        for (const std::size_t i : m) out[i] = 1;
      } else if (m.size() >= 4) {
        halve(m, next);
      }
    }
    ranges = std::move(next);
  }
  std::vector<const Polygon*> rest;
  std::vector<std::size_t> rest_of;
  for (std::size_t i = 0; i < cands.size(); ++i)
    if (!out[i]) {
      rest.push_back(&cands[i].widening);
      rest_of.push_back(i);
    }
  const std::vector<char> rest_in = convexInsideAll(rest, r);
  for (std::size_t j = 0; j < rest.size(); ++j) out[rest_of[j]] = rest_in[j];
  return out;
}

Search::BoundaryCorner Search::cornerAt(const Vec2& q) const {
  const double tol = 1e-9 * scale_;
  BoundaryCorner c;
  std::vector<const BoundaryEdge*> at;
  for (const BoundaryEdge& e : p_.cspace.boundaryEdges())
    if (e.kind == BoundaryEdge::kObstacle && distanceToSegment(q, Segment{e.a, e.b}) <= tol)
      at.push_back(&e);
  c.edges = at.size();
  if (at.size() == 1) c.in = at[0];
  if (at.size() == 2) {  // a corner: the edge ending at q, then the one starting there
    c.in = (at[0]->b - q).norm() <= tol ? at[0] : at[1];
    c.out = c.in == at[0] ? at[1] : at[0];
  }
  return c;
}

bool Search::leavesInto(const BoundaryCorner& c, const Vec2& u) {
  const double slack = 1e-12;
  if (c.edges == 0 || c.edges > 2) return true;  // > 2, a pinch: leave it to the exact test
  if (c.edges == 1) return u.dot(c.in->normal) >= -slack;
  const bool convex = cross2(c.in->tangent, c.out->tangent) < 0.0;  // free space on the left
  const bool ok_in = u.dot(c.in->normal) >= -slack, ok_out = u.dot(c.out->normal) >= -slack;
  return convex ? ok_in || ok_out : ok_in && ok_out;
}

namespace {

// Maximal collinear runs: pieces that share an end point and a direction, chained.
std::vector<Segment> collinearRuns(std::vector<Segment> segs, double tol) {
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < segs.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < segs.size() && !merged; ++j) {
        const Segment a = segs[i], b = segs[j];
        const Vec2 da = a.b - a.a, db = b.b - b.a;
        if (std::abs(cross2(da.normalized(), db.normalized())) > 1e-12) continue;
        std::optional<Segment> m;
        if ((a.b - b.a).norm() <= tol) m = Segment{a.a, b.b};
        else if ((b.b - a.a).norm() <= tol) m = Segment{b.a, a.b};
        else if ((a.b - b.b).norm() <= tol) m = Segment{a.a, b.a};
        else if ((a.a - b.a).norm() <= tol) m = Segment{b.b, a.b};
        if (!m) continue;
        segs[i] = *m;
        segs.erase(segs.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
      }
  }
  return segs;
}

}  // namespace

bool Search::subsumed(const std::string& kind, const Goal& goal) {
  const double tol = 1e-9 * scale_;
  const auto inside = [&](const Vec2& q, const Segment& r) {  // relative interior
    return distanceToSegment(q, r) <= tol && (q - r.a).norm() > tol && (q - r.b).norm() > tol;
  };
  const auto covers = [&](const BoundaryGoal& r) {
    for (const Segment& g : goal.segments) {
      bool in = false;
      for (const Segment& run : r.runs) {
        in = distanceToSegment(g.a, run) <= tol && distanceToSegment(g.b, run) <= tol;
        if (in) break;
      }
      if (!in) return false;
    }
    for (const Vec2& q : goal.points) {
      bool in = std::any_of(r.points.begin(), r.points.end(), [&](const Vec2& p) { return (p - q).norm() <= tol; });
      for (const Segment& run : r.runs) in = in || inside(q, run);
      if (!in) return false;
    }
    return true;
  };
  if (goal.closed) return false;  // only open goals (the planner's subgoals) are compared
  std::vector<BoundaryGoal>& done = boundary_goals_[kind];
  for (const BoundaryGoal& r : done)
    if (covers(r)) return true;
  done.push_back({collinearRuns(goal.segments, tol), goal.points});
  return false;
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

bool Search::regionSubsumed(int index) {
  const Node& n = nodes_[static_cast<std::size_t>(index)];
  const double tol = 1e-9 * scale_;
  const auto covers = [&](std::size_t k) {
    const Node& o = nodes_[k];
    return o.size >= n.size && o.box && n.box && boxInside(*n.box, *o.box, tol) &&
           o.step.preimage.containsSet(n.step.preimage);
  };
  if (std::any_of(region_parents_.begin(), region_parents_.end(), covers)) return true;
  region_parents_.push_back(static_cast<std::size_t>(index));
  return false;
}

bool Search::dominated(const Node& n) const {
  if (n.step.action != PlanStep::Action::kMove) return false;  // 1-D nodes: by key only
  const double tol = 1e-9 * scale_;
  // A node not yet finished is tested with what contains its finished form: its closure
  // (and the closure's box and area), all its candidate contact pieces and good vertices;
  // what covers these covers the finished node too (sound).
  std::vector<Segment> candidates;
  if (n.pending) candidates = candidateContacts(*n.pending);
  const std::vector<Segment>& contacts = n.pending ? candidates : n.good_contacts;
  const std::vector<Vec2>& vertices = n.pending ? n.pending->good_vertices : n.good_vertices;
  const auto covers = [&](const Node& o) {
    if (o.step.action != PlanStep::Action::kMove || o.size < n.size) return false;
    if (!n.box || !o.box || !boxInside(*n.box, *o.box, tol)) return false;
    for (const Segment& c : contacts)
      if (!segmentCovered(c, o.good_contacts, tol)) return false;
    for (const Vec2& v : vertices)
      if (std::none_of(o.good_vertices.begin(), o.good_vertices.end(),
                       [&](const Vec2& w) { return (v - w).norm() <= tol; }))
        return false;
    return o.step.preimage.containsSet(n.step.preimage);
  };
  return std::any_of(nodes_.begin(), nodes_.end(), covers);
}

std::optional<std::pair<PlanStatus, std::string>> Search::invalidStartOrGoal() const {
  using R = std::pair<PlanStatus, std::string>;
  const Polygon* ball = &start_polygon_;
  if (!p_.cspace.free().containsConvex({&ball, 1}).front())
    return R{PlanStatus::kInvalidStart, "the start ball (centre " + format(p_.start) + ", radius " +
                                            format(p_.start_radius) + ") is not wholly in free space"};
  if (p_.goal_is_region && p_.goal.region.difference(p_.cspace.free()).area() > 0.0)
    return R{PlanStatus::kInvalidGoal, "the goal region is not wholly in free space"};
  if (p_.goal_is_region && !position_)
    return R{PlanStatus::kInvalidGoal, "a goal region can only be recognized with position sensing"};
  if (!p_.goal_is_region && !force_)
    return R{PlanStatus::kInvalidGoal, "a goal edge can only be recognized with force sensing"};
  if (p_.goal_is_region && positionGoal(p_.goal.region, p_.position_sensing).empty())
    return R{PlanStatus::kInvalidGoal, "the goal region is narrower than 4ε"};
  return std::nullopt;
}

// A guarded move until the sensed position is in the subgoal's watched region (set, with
// the terminal region, by planStep: only a plan's steps need them).
void Search::positionNodes(int parent, int depth, const PolygonSet& region_goal, std::vector<Node>& out) {
  Termination term;
  term.on = StopOn::kRegion;
  Goal goal;
  goal.region = region_goal;
  PlanStep proto;
  proto.stop = StopOn::kRegion;
  backprojectAll(parent, depth, term, goal, {}, proto, out);
}

// A node's step as the plan lists it: a position-region step gets its watched and terminal
// regions, from the region it leads into (the next step's preimage, or the goal region), and
// a release its terminal region.
PlanStep Search::planStep(const Node& n) const {
  PlanStep step = n.step;
  if (step.stop == StopOn::kRegion && step.stop_region.empty()) {
    const PolygonSet& next =
        n.parent >= 0 ? nodes_[static_cast<std::size_t>(n.parent)].step.preimage : p_.goal.region;
    const PositionSubgoal q = positionSubgoal(next, p_.position_sensing);
    step.stop_region = q.watched;
    step.expected_region = q.terminal;
  }
  if (step.stop == StopOn::kRelease && step.expected_region.empty())
    step.expected_region = PolygonSet::unionOf(n.release_widenings);
  return step;
}

// Level 1: the final step into the goal.
void Search::firstLevel(std::vector<Node>& level) {
  if (p_.goal_is_region) {
    positionNodes(-1, 1, positionGoal(p_.goal.region, p_.position_sensing), level);
    return;
  }
  for (const StopOn on : {StopOn::kStick, StopOn::kContact}) {
    Termination term;
    term.on = on;
    PlanStep proto;
    proto.stop = on;
    proto.expected_segments = p_.goal.segments;
    backprojectAll(-1, 1, term, p_.goal, {}, proto, level);
  }
  if (!vision_) return;
  alongSurfaceNodes(-1, 1, p_.goal.segments, level);  // Type II straight into the goal
  if (!p_.camera) return;
  // Goal-driven vision + force (paper §5): from contact on a surface the camera sees,
  // converge on the goal.
  std::vector<Segment> pieces;
  try {
    pieces = visionForceConvergence(p_);
  } catch (const InputError&) {
    return;  // the goal is not in view: no such action
  }
  if (totalLength(pieces) <= totalLength(p_.goal.segments) + 1e-9 * scale_) return;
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

// The largest preimage of the level that contains the start ball.
const Node* Search::best(const std::vector<Node>& level) const {
  const Node* best = nullptr;
  for (const Node& n : level)
    if (n.step.action == PlanStep::Action::kMove && !n.pending && containsStart(n.step.preimage) &&
        (!best || n.size > best->size))
      best = &n;
  return best;
}

// Keep the largest preimages that no explored one dominates, up to the beam (if any) and
// the per-level cap. A node is dominated when an explored step's preimage contains its
// preimage and its contact cells: whatever a previous step could achieve with it, it
// achieves with the other, at the same or a smaller depth (sound, not a pruning).
std::vector<Node> Search::ordered(std::vector<Node> level) {
  // A node not yet finished is ordered by its closure's area and box.
  for (Node& n : level)
    if (n.pending && n.step.action == PlanStep::Action::kMove && !n.step.preimage.empty()) {
      n.size = n.step.preimage.area();
      n.box = n.step.preimage.enclosingBox();  // no exact evaluation of the closure
    }
  std::stable_sort(level.begin(), level.end(),
                   [](const Node& a, const Node& b) { return a.size > b.size; });
  return level;
}

bool Search::keepNext(Candidates& c) {
  const std::size_t cap = static_cast<std::size_t>(
      o_.beam > 0 ? std::min(o_.beam, o_.max_level_nodes) : o_.max_level_nodes);
  while (c.next < c.nodes.size() && !timedOut()) {
    Node& n = c.nodes[c.next++];
    if (dominated(n)) continue;
    if (n.pending && (!finish(n) || dominated(n))) continue;
    if (nodes_.size() - c.first >= cap) {
      pruned_ = true;
      c.next = c.nodes.size();
      return false;
    }
    nodes_.push_back(std::move(n));
    return true;
  }
  return false;
}

void Search::expandLevel(Phase phase, Candidates& c, std::vector<Node>& out) {
  for (std::size_t i = c.first; !found_ && !timedOut(); ++i) {
    if (i == nodes_.size() && !keepNext(c)) return;
    expand(static_cast<int>(i), phase, out);
  }
}

std::string Search::prunedMessage() const {
  return o_.beam > 0 ? "the beam (" + std::to_string(o_.beam) + " preimages per level) cut the search"
                     : "the cap of " + std::to_string(o_.max_level_nodes) +
                           " preimages per level cut the search";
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
  if (const auto bad = invalidStartOrGoal()) return finish(bad->first, bad->second);
  const auto timeout = [&] { return finish(PlanStatus::kTimeout, "the planning time budget ran out"); };
  const auto infeasible = [&](int depth) {
    return finish(PlanStatus::kInfeasible,
                  "every new preimage is contained in one already explored: no plan exists "
                  "within the action set and candidate directions up to " +
                      std::to_string(depth) + " step(s)");
  };
  std::vector<Node> level;
  try {
    firstLevel(level);
  } catch (const InputError& e) {
    return finish(PlanStatus::kInvalidGoal, e.what());
  }
  for (int depth = 1;; ++depth) {
    plan.levels = depth;
    if (o_.progress) o_.progress(depth, level.size(), backprojections_);
    const bool cut_short = timedOut();  // a level cut short by the time budget proves nothing
    if (const Node* b = best(level)) {
      plan.steps.push_back(planStep(*b));
      for (int k = b->parent; k >= 0; k = nodes_[static_cast<std::size_t>(k)].parent)
        plan.steps.push_back(planStep(nodes_[static_cast<std::size_t>(k)]));
      return finish(PlanStatus::kFound, "");
    }
    if (cut_short) return timeout();
    if (depth >= max_steps_) {
      if (pruned_) return finish(PlanStatus::kPruned, "no plan found, and nothing is proven: " + prunedMessage());
      if (level.empty()) return infeasible(depth);
      return finish(PlanStatus::kStepLimit, "no plan within " + std::to_string(max_steps_) +
                                                " steps (proven for the action set and candidate "
                                                "directions)");
    }
    Candidates c{ordered(std::move(level)), 0, nodes_.size()};
    level.clear();
    found_ = false;
    if (vision_) {
      std::vector<Subgoal> crossings;
      deferred_ = &crossings;
      expandLevel(Phase::kVisual, c, level);
      deferred_ = nullptr;
      backprojectRoundRobin(crossings, level);
    }
    expandLevel(Phase::kOther, c, level);
    if (timedOut()) return timeout();
    if (nodes_.size() == c.first) {  // nothing kept
      if (pruned_) return finish(PlanStatus::kPruned, "no plan found, and nothing is proven: " + prunedMessage());
      return infeasible(depth);
    }
  }
}

}  // namespace

Plan searchPlan(const PlanningProblem& problem, const std::string& scene_name,
                const PlannerOptions& options) {
  return Search(problem, options).run(scene_name);
}

}  // namespace viscon::planning_detail
