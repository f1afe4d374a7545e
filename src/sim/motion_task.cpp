// MotionTask: the preparation of one motion's watched and goal sets, and the event loop
// that runs it in the model world.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/sim/model_world.h"
#include "watch_geometry.h"

namespace viscon {

using sim_detail::distanceToSegment;
using sim_detail::RingSet;

struct MotionTask::Data {
  Vec2 unit_velocity = Vec2::UnitX();
  double theta = 0.0;
  double tolerance = 0.0;
  std::vector<Segment> goal_segments;
  std::vector<Vec2> goal_points;  // kRelease: single boundary points (vertices)
  RingSet goal_region;
  // The watched set: segments (kCrossing) or the boundary of the watched region (kRegion).
  bool watching = false;
  std::vector<Segment> watched_segments;
  RingSet watched_region;
  RayShooter watched_shooter{std::vector<Segment>{}};
  // kContact with a sensed-normal condition (zero normal: none).
  Vec2 normal = Vec2::Zero();
  double normal_cone = 0.0;
  // Per edge (CSR): the arc-length intervals of the edge within tolerance of a watched segment.
  std::vector<std::size_t> near_start;
  std::vector<std::pair<double, double>> near;
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void checkSegments(const std::vector<Segment>& segments, const std::string& what) {
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string name = what + " " + std::to_string(i);
    requireFinite(segments[i].a, name);
    requireFinite(segments[i].b, name);
    if (segments[i].a == segments[i].b)
      throw InputError(name + ": expected a segment of non-zero length, got the point " +
                       format(segments[i].a));
  }
}

// The watched set's per-edge intervals: the arc-length intervals of every edge within
// tolerance of a watched segment (CSR in data.near_start / data.near).
void prepareNearIntervals(const ModelWorld& world, const std::vector<Segment>& watched,
                          MotionTask::Data& data) {
  const std::vector<BoundaryEdge>& edges = world.edges();
  data.near_start.assign(edges.size() + 1, 0);
  data.near.clear();
  const double tol = data.tolerance;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Box box = Box::around(std::array{edges[e].a, edges[e].b}).expanded(2.0 * tol);
    for (const Segment& s : watched) {
      if (!box.overlaps(Box::around(std::array{s.a, s.b}))) continue;
      if (const auto iv = sim_detail::nearInterval(edges[e].a, edges[e].tangent,
                                                   world.edgeLength(static_cast<int>(e)), s, tol))
        data.near.push_back(*iv);
    }
    data.near_start[e + 1] = data.near.size();
  }
}

// The part of the loop that changes from event to event.
class Runner {
 public:
  Runner(const MotionTask& task, const MotionTask::Data& data, VelocityPolicy& policy,
         const RunOptions& options, const RunContext& context, Outcome& out)
      : task_(task),
        data_(data),
        world_(task.world()),
        policy_(policy),
        options_(options),
        sensor_(context.normal_sensor),
        out_(out),
        friction_(task.motion().friction) {}

  void execute(const Vec2& start, const std::optional<Contact>& known) {
    x_ = start;
    Containment where = Containment::kOutside;
    if (known && !known->free() && start.allFinite())
      where = Containment::kBoundary;  // trusted: where a previous run stopped
    else if (start.allFinite())
      where = world_.locate(start);
    if (where == Containment::kOutside) return finish(RunStatus::kInvalidStart);
    policy_.reset();
    if (sensor_) sensor_->reset();
    moveTo(start);
    if (where == Containment::kBoundary) {
      contact_ = known && !known->free() ? *known : world_.contactAt(start);
      if (!contact_.free() && !contact_.atVertex())
        along_ = std::clamp((start - edge(contact_.edge).a).dot(edge(contact_.edge).tangent), 0.0,
                            world_.edgeLength(contact_.edge));
    }
    touched_ = world_.touchesObstacle(contact_);  // a release motion may start in contact
    if (startTerminates()) return;
    decide(PolicyEvent::kStart);
    while (!done_) step();
  }

 private:
  const BoundaryEdge& edge(int e) const { return world_.edges()[static_cast<std::size_t>(e)]; }

  void moveTo(const Vec2& p) {
    x_ = p;
    if (options_.record_path) out_.path.push_back(p);
  }

  void finish(RunStatus status) {
    out_.status = status;
    out_.point = x_;
    out_.time = time_;
    out_.contact = contact_;
    done_ = true;
  }

  // The predicate fired at x_.
  void terminate() { finish(task_.inGoal(x_) ? RunStatus::kGoal : RunStatus::kOutsideGoal); }

  // Does the contact predicate fire at contact_? Without a sensed-normal condition at every
  // obstacle contact; with one when the sensed normal lies in the condition's cone.
  bool contactFires() {
    if (task_.stopOn() != StopOn::kContact || !world_.touchesObstacle(contact_)) return false;
    if (data_.normal.isZero()) return true;
    const auto obstacleNormal = [&](int e) -> const Vec2* {
      if (e < 0 || edge(e).kind != BoundaryEdge::kObstacle) return nullptr;
      return &edge(e).normal;
    };
    const Vec2* a = obstacleNormal(contact_.edge);
    const Vec2* b = contact_.atVertex() ? obstacleNormal(contact_.next) : nullptr;
    if (!a) std::swap(a, b);
    if (!b) b = a;
    const auto inCone = [&](const Vec2& n) {
      return std::abs(std::atan2(cross2(data_.normal, n), data_.normal.dot(n))) <=
             data_.normal_cone;
    };
    if (sensor_) return inCone(sensor_->sense(*a, *b));
    return inCone(*a) || inCone(*b);
  }

  bool startTerminates() {
    const StopOn on = task_.stopOn();
    bool fired = contactFires();
    if (on == StopOn::kCrossing)
      for (const Segment& s : data_.watched_segments)
        fired = fired || distanceToSegment(x_, s) <= data_.tolerance;
    if (on == StopOn::kRegion) fired = data_.watched_region.containsWithin(x_, data_.tolerance);
    if (fired) {
      terminate();
      return true;
    }
    if (world_.touchesBounds(contact_)) {
      finish(RunStatus::kBounds);
      return true;
    }
    return false;
  }

  // After arriving at a new boundary contact (by flight or at a corner).
  bool arrivalTerminates() {
    touched_ = touched_ || world_.touchesObstacle(contact_);
    if (contactFires() || (data_.watching && nearWatchedHere())) {
      terminate();
      return true;
    }
    if (world_.touchesBounds(contact_)) {
      finish(RunStatus::kBounds);
      return true;
    }
    return false;
  }

  bool nearWatched(int e, double u) const {
    const std::size_t k = static_cast<std::size_t>(e);
    for (std::size_t i = data_.near_start[k]; i < data_.near_start[k + 1]; ++i)
      if (data_.near[i].first <= u && u <= data_.near[i].second) return true;
    return false;
  }

  bool nearWatchedHere() const {
    if (contact_.atVertex())
      return nearWatched(contact_.edge, world_.edgeLength(contact_.edge)) ||
             nearWatched(contact_.next, 0.0);
    return nearWatched(contact_.edge, along_);
  }

  // Arc length from u, moving in `sense` along edge e, to the first point near a watched
  // segment (∞ if none).
  double nearWatchedAhead(int e, double u, int sense) const {
    const std::size_t k = static_cast<std::size_t>(e);
    double best = kInf;
    for (std::size_t i = data_.near_start[k]; i < data_.near_start[k + 1]; ++i) {
      const auto [lo, hi] = data_.near[i];
      if (sense > 0 && hi >= u) best = std::min(best, std::max(lo, u) - u);
      if (sense < 0 && lo <= u) best = std::min(best, u - std::min(hi, u));
    }
    return best;
  }

  void decide(PolicyEvent::Kind kind) {
    PolicyEvent event;
    event.kind = kind;
    event.time = time_;
    event.position = x_;
    event.edge = contact_.edge;
    event.next_edge = contact_.next;
    event.inward = world_.inwardNormal(contact_);
    event.decision = out_.decisions++;
    const double s = policy_.choose(event);
    if (!(s >= -1.0 && s <= 1.0))
      throw InputError("velocity policy '" + policy_.describe() +
                       "': expected a cone coordinate in [-1, 1], got " + format(s));
    direction_ = task_.direction(s);
    switch_ = policy_.nextSwitch(time_);
    if (!(switch_ > time_))
      throw InputError("velocity policy '" + policy_.describe() +
                       "': expected a next switch time after " + format(time_) + ", got " +
                       format(switch_));
  }

  void step() {
    if (out_.events + out_.switches >= options_.max_events || time_ > options_.max_time)
      return finish(RunStatus::kBudget);
    const ContactResponse r = world_.respond(contact_, direction_, friction_);
    switch (r.kind) {
      case ContactResponse::kStick:
        return stick();
      case ContactResponse::kFree:
        if (releaseFires()) return release();
        return fly();
      case ContactResponse::kSlide:
        return slide(r);
    }
  }

  // The release predicate fires where the damper takes the point off the C-obstacle boundary
  // (the response at its contact is free: past a convex vertex, out of a concave one, or a
  // direction that points away from the edge), once it has touched an obstacle in this
  // motion. The contact force is then zero.
  bool releaseFires() const {
    return task_.stopOn() == StopOn::kRelease && touched_ && world_.touchesObstacle(contact_);
  }

  // Terminates at the lift-off point itself, which is on the boundary (contact_ is kept for
  // the next motion's start).
  void release() {
    ++out_.events;
    terminate();
  }

  void stick() {
    if (task_.stopOn() == StopOn::kStick) return terminate();
    if (!std::isfinite(switch_) || permanentlyStuck()) return finish(RunStatus::kStuck);
    time_ = switch_;  // wait, stuck, for the policy's next decision
    ++out_.switches;
    decide(PolicyEvent::kSwitch);
  }

  // No direction in the closed cone moves the point from its contact. The damper's response
  // is constant between the critical directions of the incident edges (±t, ±n and the
  // friction-cone sides), so the cone extremes, those directions and the midpoints between
  // them decide it.
  bool permanentlyStuck() const {
    const double theta = data_.theta;
    if (theta == 0.0) return true;
    std::array<double, 32> s{};
    std::size_t n = 0;
    s[n++] = -1.0;
    s[n++] = 1.0;
    const Vec2& v = data_.unit_velocity;
    const double phi = std::atan(friction_);
    for (const int e : {contact_.edge, contact_.next}) {
      if (e < 0) continue;
      const Vec2& t = edge(e).tangent;
      const Vec2& nn = edge(e).normal;
      const Vec2 side = std::sin(phi) * t;
      for (const Vec2& c : {Vec2(t), Vec2(-t), Vec2(nn), Vec2(-nn),
                            Vec2(-std::cos(phi) * nn + side), Vec2(-std::cos(phi) * nn - side)}) {
        const double alpha = std::atan2(cross2(v, c), v.dot(c));
        if (std::abs(alpha) < theta) s[n++] = alpha / theta;
      }
    }
    std::sort(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
    const std::size_t critical = n;
    for (std::size_t i = 0; i + 1 < critical; ++i) s[n++] = 0.5 * (s[i] + s[i + 1]);
    for (std::size_t i = 0; i < n; ++i)
      if (world_.respond(contact_, task_.direction(s[i]), friction_).kind !=
          ContactResponse::kStick)
        return false;
    return true;
  }

  void fly() {
    const std::optional<ModelWorld::Hit> hit = world_.shoot(x_, direction_, contact_);
    const double t_hit = hit ? hit->t : kInf;
    double t_watch = kInf;
    if (data_.watching)
      if (const auto w = data_.watched_shooter.shoot(x_, direction_)) t_watch = w->t;
    const double t_switch = switch_ - time_;
    if (t_watch <= t_hit && t_watch <= t_switch && t_watch < kInf) {
      advanceFree(t_watch);
      ++out_.events;
      return terminate();
    }
    if (t_switch < t_hit) {
      advanceFree(t_switch);
      ++out_.switches;
      time_ = switch_;
      return decide(PolicyEvent::kSwitch);
    }
    if (!hit) {
      // Only rounding lets a ray escape the closed boundary: it has left the bounds.
      contact_ = {};
      if (world_.bounds().locate(x_) != Containment::kOutside)
        moveTo(world_.bounds().rayExit(x_, direction_).point);
      return finish(RunStatus::kBounds);
    }
    time_ += hit->t;
    ++out_.events;
    contact_ = hit->contact;
    along_ = hit->along;
    moveTo(hit->point);
    if (arrivalTerminates()) return;
    decide(PolicyEvent::kTouch);
  }

  void advanceFree(double t) {
    time_ += t;
    contact_ = {};
    moveTo(x_ + t * direction_);
  }

  void slide(const ContactResponse& r) {
    const int e = r.edge;
    const double length = world_.edgeLength(e);
    const bool from_vertex = contact_.atVertex();
    if (from_vertex) along_ = e == contact_.edge ? length : 0.0;
    contact_ = {e, -1};
    // Leaving a vertex onto one edge: the force sensor now sees that edge's normal alone.
    if (from_vertex && !data_.normal.isZero() && contactFires()) return terminate();
    const double room = r.sense > 0 ? length - along_ : along_;
    const double t_end = room / r.speed;
    const double t_watch = data_.watching ? nearWatchedAhead(e, along_, r.sense) / r.speed : kInf;
    const double t_switch = switch_ - time_;
    if (t_watch <= t_end && t_watch <= t_switch) {
      advanceAlong(e, r, t_watch);
      ++out_.events;
      return terminate();
    }
    if (t_switch < t_end) {
      advanceAlong(e, r, t_switch);
      ++out_.switches;
      time_ = switch_;
      return decide(PolicyEvent::kSwitch);
    }
    time_ += t_end;
    ++out_.events;
    const BoundaryEdge& E = edge(e);
    if (r.sense > 0) {
      contact_ = {e, world_.nextEdge(e)};
      moveTo(E.b);
    } else {
      contact_ = {world_.previousEdge(e), e};
      moveTo(E.a);
    }
    if (arrivalTerminates()) return;
    decide(PolicyEvent::kCorner);
  }

  void advanceAlong(int e, const ContactResponse& r, double t) {
    time_ += t;
    along_ = std::clamp(along_ + r.sense * r.speed * t, 0.0, world_.edgeLength(e));
    moveTo(edge(e).a + along_ * edge(e).tangent);
  }

  const MotionTask& task_;
  const MotionTask::Data& data_;
  const ModelWorld& world_;
  VelocityPolicy& policy_;
  const RunOptions& options_;
  NormalSensor* sensor_;
  Outcome& out_;
  const double friction_;

  Vec2 x_ = Vec2::Zero();
  Vec2 direction_ = Vec2::UnitX();
  Contact contact_;
  double along_ = 0.0;  // arc length on contact_.edge when on its interior
  double time_ = 0.0;
  double switch_ = kInf;
  bool touched_ = false;  // an obstacle was touched during this motion (kRelease)
  bool done_ = false;
};

}  // namespace

MotionTask::MotionTask(const ModelWorld& world, const MotionModel& motion,
                       const Termination& termination, const Goal& goal)
    : world_(&world), motion_(motion), on_(termination.on) {
  motion_.validate();
  checkSegments(goal.segments, "goal segment");
  checkSegments(termination.crossings, "watched segment");
  auto data = std::make_shared<Data>();
  data->unit_velocity = motion_.unitVelocity();
  data->theta = motion_.cone_half_angle;
  data->tolerance = world.tolerance();
  data->goal_segments = goal.segments;
  for (std::size_t i = 0; i < goal.points.size(); ++i)
    requireFinite(goal.points[i], "goal point " + std::to_string(i));
  data->goal_points = goal.points;
  std::vector<Segment> watched;
  if (on_ == StopOn::kCrossing) {
    data->watched_segments = termination.crossings;
    data->watched_segments.insert(data->watched_segments.end(), goal.segments.begin(),
                                  goal.segments.end());
    watched = data->watched_segments;
  } else if (on_ == StopOn::kRegion) {
    data->goal_region = RingSet(goal.region);
    data->watched_region = RingSet(termination.region.unionWith(goal.region));
    watched = data->watched_region.segments();
  }
  data->watching = !watched.empty();
  data->watched_shooter = RayShooter(watched);
  prepareNearIntervals(world, watched, *data);
  if (on_ == StopOn::kContact && termination.normal.norm() > 0.0) {
    requireFinite(termination.normal, "contact normal condition");
    requireFinite(termination.normal_cone, "contact normal cone");
    data->normal = termination.normal.normalized();
    data->normal_cone = termination.normal_cone;
  }
  data_ = std::move(data);
}

MotionTask MotionTask::shiftedWatch(const Vec2& shift) const {
  requireFinite(shift, "watched-set shift");
  auto data = std::make_shared<Data>(*data_);
  const auto moved = [&](std::vector<Segment> segments) {
    for (Segment& s : segments) {
      s.a += shift;
      s.b += shift;
    }
    return segments;
  };
  std::vector<Segment> watched;
  if (on_ == StopOn::kCrossing) {
    data->watched_segments = moved(data->watched_segments);
    watched = data->watched_segments;
  } else if (on_ == StopOn::kRegion) {
    data->watched_region = RingSet(moved(data->watched_region.segments()));
    watched = data->watched_region.segments();
  }
  data->watched_shooter = RayShooter(watched);
  prepareNearIntervals(*world_, watched, *data);
  return MotionTask(*world_, motion_, on_, std::move(data));
}

Vec2 MotionTask::direction(double s) const {
  const double a = s * data_->theta;
  const double c = std::cos(a), sn = std::sin(a);
  const Vec2& v = data_->unit_velocity;
  return Vec2(c * v.x() - sn * v.y(), sn * v.x() + c * v.y());
}

bool MotionTask::inGoal(const Vec2& p) const {
  if (on_ == StopOn::kRegion) return data_->goal_region.containsWithin(p, data_->tolerance);
  for (const Segment& s : data_->goal_segments)
    if (distanceToSegment(p, s) <= data_->tolerance) return true;
  for (const Vec2& q : data_->goal_points)
    if ((p - q).norm() <= data_->tolerance) return true;
  return false;
}

Outcome MotionTask::run(const Vec2& start, VelocityPolicy& policy, const RunOptions& options,
                        const RunContext& context) const {
  std::string why;
  if (!options.isValid(&why)) throw InputError("run options: " + why);
  Outcome out;
  Runner(*this, *data_, policy, options, context, out).execute(start, context.contact);
  return out;
}

Outcome simulate(const ModelWorld& world, const Vec2& start, const MotionModel& motion,
                 const Termination& termination, const Goal& goal, VelocityPolicy& policy,
                 const RunOptions& options) {
  return MotionTask(world, motion, termination, goal).run(start, policy, options);
}

bool RunOptions::isValid(std::string* why) const {
  const auto fail = [&](const std::string& message) {
    if (why) *why = message;
    return false;
  };
  if (max_events == 0) return fail("max_events must be > 0");
  if (!(max_time > 0.0)) return fail("max_time must be > 0, got " + format(max_time));
  return true;
}

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::kGoal:
      return "goal";
    case RunStatus::kOutsideGoal:
      return "terminated outside the goal";
    case RunStatus::kBounds:
      return "touched the workspace bounds";
    case RunStatus::kStuck:
      return "stuck";
    case RunStatus::kBudget:
      return "event or time budget exceeded";
    case RunStatus::kInvalidStart:
      return "start not in free space";
  }
  return "?";
}

std::string Outcome::briefReport() const {
  return std::string(toString(status)) + " at " + format(point) + ", t=" + format(time) + ", " +
         std::to_string(events) + " events, " + std::to_string(switches) + " switches";
}

}  // namespace viscon
