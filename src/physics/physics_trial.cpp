// One trial of a plan in a physics world (DESIGN §7): the trial's errors, the filtered
// sensors, the camera's readings, one runner per kind of step, and the checks after each.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "physics_trial.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/common/random.h"
#include "viscon/geometry/segment_distance.h"
#include "viscon/physics/release_detector.h"

namespace viscon::physics {

using detail::goalImage;
using detail::GoalImage;
using detail::imageShift;
using detail::kMaxShift;

namespace {

// Frames in a row without P̂'s image before a servo gives up.
constexpr int kMissingFrames = 10;

// Vision + force pushes into the sensed normal at this fraction of |v*|.
constexpr double kVisionForcePush = 0.5;

// The control error of one move: a direction inside the cone, changing at switch times.
struct ConePolicy {
  std::vector<double> times;   // switch instants (relative to the step start)
  std::vector<double> angles;  // angle in force from times[i]
  std::string kind;
  double at(double t) const {
    std::size_t i = 0;
    while (i + 1 < times.size() && t >= times[i + 1]) ++i;
    return angles[i];
  }
  double lastSwitch() const { return times.back(); }
  // Time since the direction last changed (the step's start counts as a change).
  double sinceChange(double t) const {
    std::size_t i = 0;
    while (i + 1 < times.size() && t >= times[i + 1]) ++i;
    return t - times[i];
  }
};

ConePolicy drawPolicy(SplitMix64& rng, double theta, double period) {
  ConePolicy p;
  const double u = rng.uniform(0, 1);
  p.times.push_back(0.0);
  if (u < 0.2) {
    p.kind = "cone extreme −θ";
    p.angles.push_back(-theta);
  } else if (u < 0.4) {
    p.kind = "cone extreme +θ";
    p.angles.push_back(theta);
  } else if (u < 0.7) {
    p.kind = "constant direction";
    p.angles.push_back(rng.uniform(-theta, theta));
  } else {
    p.kind = "switching between the extremes";
    double t = 0.0;
    double a = rng.uniform(0, 1) < 0.5 ? -theta : theta;
    p.angles.push_back(a);
    const int switches = 1 + static_cast<int>(rng.uniform(0, 4));
    for (int k = 0; k < switches; ++k) {
      t += rng.uniform(0.05, 0.5) * period;
      a = -a;
      p.times.push_back(t);
      p.angles.push_back(a);
    }
  }
  return p;
}

// The instant where P̂'s image offset w (pixels) reaches 0, extrapolated linearly from two
// frames (w0 exposed at t0, w1 at t1), if it falls before `horizon`; NaN otherwise.
double predictedCrossing(double w0, double t0, double w1, double t1, double horizon) {
  if (!(std::isfinite(w0) && std::isfinite(t0) && t1 > t0)) return std::nan("");
  const double rate = (w1 - w0) / (t1 - t0);
  if (!(rate * w1 < 0)) return std::nan("");  // not approaching the feature's image
  const double t = t1 - w1 / rate;
  return t <= horizon ? t : std::nan("");
}

// A frictionless contact's force lies along its edge's normal: where a contact step ends
// with the sensed force (the filtered, 10 ms mean) within 3° of the normal of one of the
// step's terminal edges (the side facing the force; 3°: about the most the arm's 1° joint
// offsets turn its tool frame in the plane), the angle between the two is the force sensor
// frame's error, and the world turns its readings back by it (a force further off is a
// corner's, between its edges' normals). On the arm the wrist
// force reaches the world frame through the wrong model's tool orientation, 0.3°–0.8° off
// in start_above_hole's failed trials: the admittance's answer B⁻¹F then had a tangential
// part as large as the sliding command's (0.87 % of |v*|, the planner's 0.5° margin), and
// the tool stuck on the block's top.
void calibrateOnContact(ExecutionWorld& w, const PlanStep& s, const Vec2& force, double f_contact) {
  if (!(force.norm() > f_contact)) return;
  const Vec2 f = force.normalized();
  double best = 3.0 * std::numbers::pi / 180.0;
  std::optional<double> turn;
  for (const Segment& e : s.expected_segments) {
    const Vec2 d = e.b - e.a;
    if (d.norm() == 0.0) continue;
    Vec2 n = rotateCcw90(Vec2(d.normalized()));
    if (n.dot(f) < 0) n = -n;
    const double angle = std::atan2(cross2(n, f), n.dot(f));
    if (std::abs(angle) < best) {
      best = std::abs(angle);
      turn = angle;
    }
  }
  if (turn) w.calibrateForceFrame(*turn);
}

// How a step ended: on its predicate (done), or early, with the reason and a sentence.
struct StepEnd {
  bool done = false;
  FailureReason reason = FailureReason::kBudget;
  std::string why;
};

// P̂'s image in a camera frame: rendered and extracted, or predicted from the true P̂ plus
// an image error η. A frame without P̂ (occluded at the end of a line, or a sub-threshold
// marker) keeps the last command; more than kMissingFrames in a row end the step.
struct MarkerTrack {
  int missing = 0;
  std::optional<double> px;  // the last frame's reading
  bool fresh() const { return missing == 0 && px.has_value(); }
};

// The witness of a visual crossing: P̂'s image offset from the feature's, pixels; or P̂
// vanishing right next to the feature's image (it passed behind the occluding feature: the
// crossing of the feature's own ray).
struct Witness {
  double value = std::nan("");
  bool vanished = false;  // P̂ disappeared right next to the feature's image
  bool lost = false;      // P̂ not seen, elsewhere
};

bool crossed(double before, const Witness& now) {
  return now.vanished ||
         (std::isfinite(before) && std::isfinite(now.value) && (before > 0) != (now.value > 0));
}

// What a guarded move keeps from frame to frame.
struct MoveState {
  ConePolicy policy;
  double normal_error = 0.0;  // the sensed normal's rotation, within [−Kδ, Kδ]
  Vec2 v0 = Vec2::Zero();     // commanded unit direction
  std::optional<ReleaseDetector> release;
  // A visual crossing's witness and the frames it came from.
  int feature = -1;
  double eta = 0.0, last_w = std::nan("");
  bool frame_state = false;  // a frame's state saved to roll back to
  double last_marker = std::nan("");
  double last_exposure = std::nan(""), stop_at = std::nan("");
  double last_w_exposure = std::nan("");  // the exposure of the frame last_w is from
  bool was_visible = false;               // P̂ seen in the previous frame
  double last_halfwidth = 0.0;
  double contact_since = std::nan("");    // when the contact sensed now began
  double stuck_since = std::nan("");      // when the speed last fell under the threshold
};

int featureIndex(const Scene& scene, const std::string& name) {
  for (std::size_t f = 0; f < scene.features.size(); ++f)
    if (scene.features[f].name == name) return static_cast<int>(f);
  return -1;
}

}  // namespace

// One trial of a plan in one world (DESIGN §7): the trial's errors, drawn in a fixed order
// from its seed, the filtered sensors, the camera's readings, and one runner per kind of
// step, each of which ends only on sensed quantities.
class PhysicsTrial {
 public:
  PhysicsTrial(const PhysicsExecutor::Impl& m, ExecutionWorld& w, std::uint64_t seed,
               std::uint64_t trial, bool record, bool trace, const StepEndHook* on_step_end);
  /// The trial, with the world's figures of it (ExecutionWorld::trialFigures).
  TrialResult run();

 private:
  TrialResult runSteps();
  void tracePoint();
  void sense();
  void advance();
  Vec2 filteredForce() const;
  // The sensed configuration: the world's sensed position, calibrated on contacts, plus this
  // step's sensing error.
  Vec2 sensed() const { return calibrated() + step_error_; }
  Vec2 calibrated() const { return w_.sensedPosition() - offset_; }
  void calibratePosition();
  double residualError(const Vec2& normal) const;
  bool inContact() const { return filteredForce().norm() > f_contact_; }
  bool stuck() const;
  LineReading measure(bool with_robot);
  const LineReading& measureFeatures();
  bool readMarker(MarkerTrack& track, double eta);
  Witness witness(MoveState& s);
  bool overBudget(StepEnd& end) const;
  bool atBounds(StepEnd& end) const;
  StepEnd move(const PlanStep& s, std::size_t k);
  bool moveStops(const PlanStep& s, MoveState& st, double t);
  bool crossingStops(MoveState& st);
  bool inRegion(const PlanStep& s, const Vec2& x) const;
  bool localiseCrossing(MoveState& st, bool frame_crossed);
  StepEnd alongSurface(const PlanStep& s);
  StepEnd visionForce(const PlanStep& s);
  bool finishStep(std::size_t k, const StepEnd& end);
  std::string report(const std::string& what) const;

  const PhysicsExecutor::Impl& m_;
  const Scene& scene_;
  ExecutionWorld& w_;
  const std::uint64_t trial_;
  const bool record_, trace_;
  const StepEndHook* on_step_end_;
  // The scene's bounds times K, and the controller's constants.
  double theta_, eps_, delta_, visual_px_, speed_, h_, max_time_, f_contact_, v_stuck_;
  int frame_steps_, window_;
  long record_every_, trace_every_, ticks_ = 0;
  SplitMix64 rng_;
  TrialResult r_;
  // The running step: its number, position error, start time and what its report adds.
  int running_ = 0;
  Vec2 step_error_ = Vec2::Zero();
  double t0_ = 0.0;
  std::string seen_;
  // The camera: the controller's model, the features' images, the last frame.
  std::optional<Camera2D> believed_;
  const Camera2D* model_camera_ = nullptr;
  std::vector<double> predicted_features_, feature_px_;
  LineImage image_;
  bool rendered_ = false;
  double exposure_ = 0.0;  // of the last frame read
  bool features_measured_ = false;
  LineReading empty_;  // the frame without the robot
  LineReadingOptions marker_only_;
  // Filtered sensors: the contact force and the speed averaged over the last window steps.
  std::deque<Vec2> forces_;
  std::deque<double> speeds_;
  Vec2 force_sum_ = Vec2::Zero();
  double speed_sum_ = 0.0;
  bool bounds_ = false;
  // The position sensor's calibration on contacts: the world's error bound and its growth
  // per unit of motion, the offset taken off its readings, where it was last corrected.
  double position_bound_ = 0.0, error_growth_ = 0.0, friction_angle_ = 0.0;
  Vec2 offset_ = Vec2::Zero();
  struct Calibration {
    Vec2 n, at;  // the contact's normal and where the reading was last corrected along it
  };
  std::vector<Calibration> calibrations_;  // at most two, their normals over 30° apart
  double contact_since_ = std::nan("");    // when the contact sensed now began
  // When the force frame's calibration last turned it by a noticeable amount (over 0.1°).
  double frame_turned_at_ = -std::numeric_limits<double>::infinity();
  double frame_turn_ = 0.0;  // the force frame's calibration so far (within ±3°)
};

PhysicsTrial::PhysicsTrial(const PhysicsExecutor::Impl& m, ExecutionWorld& w, std::uint64_t seed,
                           std::uint64_t trial, bool record, bool trace,
                           const StepEndHook* on_step_end)
    : m_(m), scene_(m.scene), w_(w), trial_(trial), record_(record), trace_(trace),
      on_step_end_(on_step_end), rng_(Executor::trialSeed(seed, trial)) {
  const double K = m.options.inflate;
  const SceneUncertainty& u = scene_.uncertainty;
  theta_ = K * u.control_cone_deg * std::numbers::pi / 180.0;
  eps_ = K * u.position_sensing;
  delta_ = K * u.force_normal_deg * std::numbers::pi / 180.0;
  visual_px_ = K * u.visual_px;
  speed_ = m.world.speed;
  h_ = w.timestep();
  frame_steps_ = std::max(1, static_cast<int>(std::lround(1.0 / (m.options.camera_rate * h_))));
  max_time_ = m.options.max_time * m.diagonal / speed_;
  f_contact_ = 0.02 * w.gain() * speed_;  // 2 % of a head-on push
  v_stuck_ = 0.004 * speed_;  // below sin(0.5°): the planner's robust margin
  window_ = m.filter_window;  // 10 ms
  record_every_ = std::max(1L, static_cast<long>(0.01 * m.diagonal / (speed_ * h_)));
  trace_every_ = std::max(1L, std::lround(m.options.trace_period / h_));
  w.beginTrial(Executor::trialSeed(seed, trial) ^ 0x9e3779b97f4a7c15ULL);
  marker_only_.edges = false;
  position_bound_ = w.positionErrorBound();
  error_growth_ = w.positionErrorGrowth();
  friction_angle_ = std::atan(u.friction);
}

// Ground truth beside the sensed position of the running step.
void PhysicsTrial::tracePoint() {
  r_.trace.push_back({w_.time(), running_, w_.position(), sensed(),
                      w_.touch().force});
}

void PhysicsTrial::sense() {
  const PlanarTouch t = w_.touch();
  bounds_ = t.bounds;
  forces_.push_back(t.force);
  force_sum_ += t.force;
  const double v = w_.sensedVelocity().norm();
  speeds_.push_back(v);
  speed_sum_ += v;
  if (static_cast<int>(forces_.size()) > window_) {
    force_sum_ -= forces_.front();
    forces_.pop_front();
    speed_sum_ -= speeds_.front();
    speeds_.pop_front();
  }
}

void PhysicsTrial::advance() {
  w_.step(1);
  sense();
  if (!inContact()) contact_since_ = std::nan("");
  else if (std::isnan(contact_since_)) contact_since_ = w_.time();
  if (position_bound_ > 0 && inContact()) calibratePosition();
  ++ticks_;
  if (record_ && ticks_ % record_every_ == 0) r_.path.push_back(w_.position());
  if (trace_ && ticks_ % trace_every_ == 0) tracePoint();
}

Vec2 PhysicsTrial::filteredForce() const {
  return Vec2(force_sum_ / double(std::max<std::size_t>(forces_.size(), 1)));
}

// The position sensor calibrated on contacts, in a world whose own position sensing is off
// (ExecutionWorld::positionErrorBound: the arm's wrong kinematic model). Resting on an
// obstacle edge, the reference point lies the sphere's radius off the edge's line along its
// outward normal, so the reading's component along that normal is known. The edge is the one
// whose normal lies within 3° plus the friction angle of the sensed force (the force of a
// frictionless contact lies along it; 3° for the sensor frame's error) and whose segment
// passes within the error bound of the calibrated reading; where edges of different lines
// qualify (a corner, faces closer together than the bound), nothing is corrected. The
// offset's component along the edge is kept. On a frictionless edge the same contact
// calibrates the force sensor's frame (the force lies along the normal: the angle between
// them is the frame's error, as calibrateOnContact at a contact step's end), once the contact
// has lasted twice the force filter's window (the impact's spike is over) and until twice
// the world's response time, a fiftieth of the angle a step (the filtered force holds the
// last 10 ms of readings, turned by the earlier corrections), ±3° in all. Not later: sliding
// into a corner at sin(0.5°) of |v*|, the corner's second edge pushes so gently at first
// that the force turns from the first edge's normal by hundredths of a degree per second,
// and a calibration that followed it turned fig3's frame by 90° (the arm climbed the
// block's side). While it turns the frame by more than 0.1° the admittance's answer is
// changing, and sticking is not sensed (as after a new command). Sliding along the edge,
// the command's tangential part is what moves the robot, and a sensor frame turned by ψ
// adds |v*| sin ψ to it through the admittance (the arm's wrong Jacobian turns the command
// and the admittance's answer alike, and the surface takes the normal part: to first order
// only ψ is left): fig3's force-only slide toward the block at 0.5° (the planner's margin)
// ran the wrong way where ψ exceeded 0.5° (trials 5 and 14: 0.79° and 0.94°), and stopped
// as stuck where it nearly cancelled it (trial 9: 0.41°).
void PhysicsTrial::calibratePosition() {
  const Vec2 f = filteredForce().normalized();
  const double cos_tol = std::cos(3.0 * std::numbers::pi / 180.0 + friction_angle_);
  const Vec2 x = calibrated();
  const ContactEdge* found = nullptr;
  double gap = 0.0;
  for (const ContactEdge& e : m_.contact_edges) {
    if (e.n.dot(f) < cos_tol) continue;
    const double len = (e.b - e.a).norm();
    const double along = (x - e.a).dot(e.b - e.a) / len;
    const double g = e.n.dot(x - e.a) - m_.world.robot_radius;
    if (along < -position_bound_ || along > len + position_bound_ || std::abs(g) > position_bound_)
      continue;
    const bool collinear = found && found->n.dot(e.n) > 1.0 - 1e-9 &&
                           std::abs(e.n.dot(e.a - found->a)) < 1e-9 * m_.diagonal;
    if (found && !collinear) return;  // ambiguous
    found = &e;
    gap = g;
  }
  if (!found) return;
  const double turn = std::atan2(cross2(found->n, f), found->n.dot(f));
  const double age = w_.time() - contact_since_, max_turn = 3.0 * std::numbers::pi / 180.0;
  if (scene_.uncertainty.friction == 0.0 && age >= 2 * window_ * h_ &&
      age <= 2 * w_.responseTime() && std::abs(turn) < max_turn) {
    const double step = std::clamp(0.02 * turn, -max_turn - frame_turn_, max_turn - frame_turn_);
    w_.calibrateForceFrame(step);
    frame_turn_ += step;
    if (std::abs(turn) > 0.1 * std::numbers::pi / 180.0) frame_turned_at_ = w_.time();
  }
  // Corrected along n, keeping the component measured along another normal, if any.
  const double cos30 = std::cos(std::numbers::pi / 6);
  Vec2 change = gap * found->n;
  std::erase_if(calibrations_, [&](const Calibration& c) { return std::abs(c.n.dot(found->n)) >= cos30; });
  if (!calibrations_.empty()) {
    const Vec2 keep = rotateCcw90(calibrations_.front().n);  // moves nothing along it
    change = gap / found->n.dot(keep) * keep;
  }
  offset_ += change;
  calibrations_.push_back({found->n, calibrated()});
}

// What the calibration leaves of the world's position error along `normal` here: the
// error's growth times the distance moved since the reading was last corrected along a
// normal within 30° of it; 0 where it never was (the plan's ε is then all the executor
// knows of).
double PhysicsTrial::residualError(const Vec2& normal) const {
  double r = 0.0;
  for (const Calibration& c : calibrations_)
    if (std::abs(c.n.dot(normal)) >= std::cos(std::numbers::pi / 6))
      r = std::max(r, error_growth_ * (calibrated() - c.at).norm());
  return r;
}

bool PhysicsTrial::stuck() const {
  return static_cast<int>(speeds_.size()) >= window_ &&
         speed_sum_ / double(speeds_.size()) < v_stuck_;
}

// A frame with the robot is read for P̂ alone; the edges come from the frame without it.
LineReading PhysicsTrial::measure(bool with_robot) {
  exposure_ = w_.senseLine(image_, with_robot);
  return with_robot ? readLineImage(*model_camera_, image_, marker_only_)
                    : readLineImage(*model_camera_, image_);
}

// The features' images, measured once with the robot hidden (the camera and features are
// static), from a rendered frame; predicted from the calibrated camera otherwise.
const LineReading& PhysicsTrial::measureFeatures() {
  if (!rendered_ || features_measured_) return empty_;
  empty_ = measure(false);
  std::vector<double> vertices;
  if (!m_.options.calibrated_camera)
    for (const SceneObstacle& o : scene_.obstacles)
      for (const Vec2& v : o.polygon)
        if (const auto px = model_camera_->projectToPixel(v)) vertices.push_back(*px);
  for (std::size_t f = 0; f < feature_px_.size(); ++f) {
    if (!std::isfinite(feature_px_[f])) continue;
    // Registered on the vertices near the feature's image: the shift varies across the
    // image with depth (parallax of the centre's error).
    std::vector<double> near;
    for (const double v : vertices)
      if (std::abs(v - feature_px_[f]) < 2 * kMaxShift) near.push_back(v);
    const double shift = near.empty() ? 0.0 : imageShift(empty_, near);
    feature_px_[f] = measureFeature(empty_, feature_px_[f] + shift).value_or(feature_px_[f] + shift);
  }
  features_measured_ = true;
  return empty_;
}

bool PhysicsTrial::readMarker(MarkerTrack& track, double eta) {  // false: P̂ lost
  track.px.reset();
  if (rendered_) {
    track.px = measure(true).marker_px;
  } else if (const auto p = m_.camera->projectToPixel(w_.position() + scene_.robot.point)) {
    track.px = *p + eta;
  }
  track.missing = track.px ? 0 : track.missing + 1;
  return track.missing <= kMissingFrames;
}

std::string PhysicsTrial::report(const std::string& what) const {
  return "step " + std::to_string(running_) + " " + what + " (sensed position " +
         format(sensed()) + seen_ + ")";
}

bool PhysicsTrial::overBudget(StepEnd& end) const {
  if (w_.time() - t0_ <= max_time_) return false;
  end.reason = FailureReason::kBudget;
  end.why = "ran out of its time budget at " + format(w_.position());
  return true;
}

bool PhysicsTrial::atBounds(StepEnd& end) const {
  if (!bounds_) return false;
  end.reason = FailureReason::kBounds;
  end.why = "touched the workspace bounds at " + format(w_.position());
  return true;
}

TrialResult PhysicsTrial::run() {
  TrialResult r = runSteps();
  r.figures = w_.trialFigures();
  return r;
}

TrialResult PhysicsTrial::runSteps() {
  const Vec2 start = m_.model.startCentre() + rng_.inDisc(m_.model.startRadius(), 0.2);
  w_.place(start);
  w_.step(1);
  if (const PlanarTouch touch = w_.touch(); touch.obstacle || touch.bounds) {
    // Not free: in the physics world the robot's body overlaps an obstacle.
    if (trace_) r_.trace.push_back({w_.time(), 0, start, w_.sensedPosition(), touch.force});
    return r_.failed(1, FailureReason::kStartNotFree, start, start,
                     "the start " + format(start) + " is not in free space (the robot touches an obstacle)");
  }
  if (record_) r_.path.push_back(start);
  if (trace_) tracePoint();
  if (on_step_end_) (*on_step_end_)(trial_, 0, true, w_);
  // The controller's camera model: the world's own belief (a camera known to 1 cm / 1°), or
  // the scene's camera.
  believed_ = w_.cameraModel();
  model_camera_ = believed_ ? &*believed_ : (m_.camera ? &*m_.camera : nullptr);
  predicted_features_ = m_.feature_px;
  if (believed_)
    for (std::size_t f = 0; f < scene_.features.size(); ++f)
      predicted_features_[f] = believed_->projectToPixel(scene_.features[f].point).value_or(std::nan(""));
  feature_px_ = predicted_features_;
  rendered_ = m_.options.rendered && m_.camera.has_value();
  for (std::size_t k = 0; k < m_.plan.steps.size(); ++k) {
    const PlanStep& s = m_.plan.steps[k];
    running_ = static_cast<int>(k + 1);
    step_error_ = rng_.inDisc(eps_, 0.3);  // position sensing error of this step
    t0_ = w_.time();
    seen_.clear();
    const StepEnd end = s.action == PlanStep::Action::kMove           ? move(s, k)
                        : s.action == PlanStep::Action::kAlongSurface ? alongSurface(s)
                                                                      : visionForce(s);
    if (!finishStep(k, end)) return r_;
  }
  const Vec2 x = w_.position();
  if (!m_.model.inGoal(x, m_.slack))
    return r_.failed(static_cast<int>(m_.plan.steps.size()), FailureReason::kMissedGoal, x, x,
                     "the last step ended at " + format(x) + ", in its expected set but not in the goal");
  r_.success = true;
  r_.point = x;
  r_.sensed = x;
  if (record_) r_.path.push_back(x);
  return r_;
}

// After a step: the checks on the simulator's ground truth (false: the trial failed).
bool PhysicsTrial::finishStep(std::size_t k, const StepEnd& end) {
  const PlanStep& s = m_.plan.steps[k];
  if (end.done && s.action == PlanStep::Action::kMove && s.stop == StopOn::kContact &&
      scene_.uncertainty.friction == 0.0)
    calibrateOnContact(w_, s, filteredForce(), f_contact_);
  const Vec2 x = w_.position();
  if (record_) r_.step_ends.push_back(x);
  const bool in_set = end.done && m_.model.inTerminalSet(static_cast<int>(k), x, m_.slack);
  if (trace_) tracePoint();
  if (on_step_end_) (*on_step_end_)(trial_, running_, in_set, w_);
  // What the executor sensed: the world's own reading (the arm's model) plus the step's error.
  const Vec2 sensed = this->sensed();
  if (!end.done) {
    r_.failed(running_, end.reason, x, sensed, report(end.why));
    return false;
  }
  if (!in_set) {
    r_.failed(running_, FailureReason::kOutsideExpected, x, sensed,
              report("ended at " + format(x) + ", " +
                     format(m_.model.distanceToTerminalSet(static_cast<int>(k), x)) +
                     " from its expected set"));
    return false;
  }
  return true;
}

// A guarded move: the commanded direction turned by the trial's cone policy until the
// step's predicate holds on sensed data.
StepEnd PhysicsTrial::move(const PlanStep& s, std::size_t k) {
  MoveState st;
  st.policy = drawPolicy(rng_, theta_, m_.diagonal / speed_);
  seen_ = ", policy " + st.policy.kind;
  // Normal condition: the sensed normal rotated by an error in [−Kδ, Kδ].
  st.normal_error = rng_.symmetric(delta_, 0.3);
  if (s.stop == StopOn::kCrossing) {
    st.feature = featureIndex(scene_, s.stop_surface);
    VISCON_CHECK(st.feature >= 0 && m_.camera, "a crossing of an unknown surface");
    measureFeatures();
    if (!rendered_) st.eta = rng_.symmetric(visual_px_, 0.3);
  }
  st.v0 = s.velocity.normalized();
  // The release detector starts with the force sensed so far.
  if (s.stop == StopOn::kRelease) st.release.emplace(f_contact_, m_.release_window[k], forces_);
  StepEnd end;
  while (!end.done) {
    if (overBudget(end)) break;
    const double t = w_.time() - t0_;
    w_.command(speed_ * rotated(st.v0, st.policy.at(t)));
    if (s.stop == StopOn::kCrossing && rendered_ && w_.rewindable() && ticks_ % frame_steps_ == 0) {
      w_.saveState();
      st.frame_state = true;
    }
    advance();
    if (atBounds(end)) break;
    if (!inContact()) st.contact_since = std::nan("");
    else if (std::isnan(st.contact_since)) st.contact_since = w_.time();
    end.done = moveStops(s, st, t);
    if (!end.done && s.stop != StopOn::kStick && inContact() && stuck() &&
        w_.time() - t0_ > st.policy.lastSwitch() + std::max(0.1, w_.responseTime())) {
      end.reason = FailureReason::kStuck;
      end.why = "stuck at " + format(w_.position());
      break;
    }
  }
  return end;
}

// The guarded move's stop predicate after one physics step commanded at step time t.
bool PhysicsTrial::moveStops(const PlanStep& s, MoveState& st, double t) {
  switch (s.stop) {
    case StopOn::kContact: {
      if (!inContact()) return false;
      if (s.stop_normal.isZero()) return true;
      const Vec2 n = rotated(filteredForce().normalized(), st.normal_error);
      const double angle = std::acos(std::clamp(n.dot(s.stop_normal.normalized()), -1.0, 1.0));
      return angle <= s.stop_normal_cone;
    }
    case StopOn::kStick: {
      // Not while the robot's velocity is still settling on a new direction: a speed
      // passing through zero on its way from the last command to this one, or from the
      // rebound of landing on a surface to the slide along it, is not sticking (an arm
      // takes w.responseTime() to get there). And sticking lasts: the speed stays under the
      // threshold for the response time too. On the arm, a switch from the cone's far
      // extreme (a slide at 36 % of |v*|) to its near one (0.87 %) rings: the slide reversed
      // to +5 %, then −2.8 %, and passed through zero 0.2 s after the switch, where fig3's
      // force-only step 3 stopped on the table (trials 16, 36, 43 of seed 1).
      const bool now = inContact() && stuck();
      if (!now) st.stuck_since = std::nan("");
      else if (std::isnan(st.stuck_since)) st.stuck_since = w_.time();
      return now && st.policy.sinceChange(t) >= w_.responseTime() &&
             w_.time() - st.contact_since >= w_.responseTime() &&
             w_.time() - frame_turned_at_ >= w_.responseTime() &&
             w_.time() - st.stuck_since >= w_.responseTime();
    }
    case StopOn::kRegion:
      return ticks_ % 4 == 0 && inRegion(s, sensed());
    case StopOn::kRelease:
      return st.release->update(forces_.back());
    case StopOn::kCrossing:
      return crossingStops(st);
  }
  return false;
}

// A position stop's predicate: the sensed position in the region, and at least the
// calibration's residual error across each of its edges (residualError along the edge's
// normal) inside it, so that the true position is in the region too.
bool PhysicsTrial::inRegion(const PlanStep& s, const Vec2& x) const {
  if (!s.stop_region.contains(x)) return false;
  if (calibrations_.empty()) return true;
  for (const Segment& e : m_.region_edges[static_cast<std::size_t>(running_ - 1)]) {
    const Vec2 d = e.b - e.a;
    if (d.norm() == 0.0) continue;
    if (distanceToSegment(x, e) < residualError(rotateCcw90(Vec2(d.normalized())))) return false;
  }
  return true;
}

// P̂'s offset from the crossing's feature in a new frame.
Witness PhysicsTrial::witness(MoveState& st) {
  Witness out;
  const double fpx = feature_px_[static_cast<std::size_t>(st.feature)];
  if (!rendered_) {
    if (const auto p = m_.camera->projectToPixel(w_.position() + scene_.robot.point))
      out.value = *p + st.eta - fpx;
    return out;
  }
  const LineReading reading = measure(true);
  if (!reading.marker_px) {
    out.vanished =
        std::isfinite(st.last_marker) && std::abs(st.last_marker - fpx) < st.last_halfwidth + 2.0;
    out.lost = !out.vanished;
    return out;
  }
  st.last_marker = *reading.marker_px;
  st.last_halfwidth = 0.5 * reading.marker_coverage;
  out.value = *reading.marker_px - fpx;
  return out;
}

// A visual crossing, at a camera frame: a sign change of the witness or P̂ vanishing next
// to the feature between two frames.
bool PhysicsTrial::crossingStops(MoveState& st) {
  if (std::isfinite(st.stop_at) && w_.time() >= st.stop_at)
    return true;  // the crossing predicted from the last two frames
  if (rendered_ && ticks_ % frame_steps_ != 0) return false;
  const double prev_exposure = st.last_exposure;
  const Witness now = witness(st);
  st.last_exposure = exposure_;
  const bool visible_before = st.was_visible;
  st.was_visible = std::isfinite(now.value);
  if (std::isnan(st.last_w)) {
    st.last_w = now.value;
    st.last_w_exposure = exposure_;
    return false;
  }
  const bool frame_crossed = crossed(st.last_w, now);
  if (rendered_ && !w_.rewindable()) {
    // The camera's frame interval is not a whole number of physics steps: now and then the
    // executor reads a frame it has read already, which says nothing new (and would cancel
    // a predicted crossing: two frames of one exposure).
    if (exposure_ <= prev_exposure) return false;
    // No rolling back: a crossing seen in a (late) frame ends the step now; one that the
    // last two frames' image motion puts before the next frame ends it at that instant (a
    // witness extrapolated linearly in time).
    if (frame_crossed) return true;
    if (std::isfinite(now.value)) {
      st.stop_at = predictedCrossing(st.last_w, st.last_w_exposure, now.value, exposure_,
                                     w_.time() + 1.5 * frame_steps_ * h_);
      st.last_w = now.value;
      st.last_w_exposure = exposure_;
    }
    return false;
  }
  // A sign change or a disappearance next to the feature between two frames, or P̂ lost
  // since the last frame (it may have vanished behind the feature within the frame
  // interval): localise by restoring the earlier frame's state and stepping one physics
  // step at a time, rendering each.
  if (frame_crossed || (rendered_ && now.lost && visible_before))
    return localiseCrossing(st, frame_crossed);
  if (std::isfinite(now.value)) st.last_w = now.value;
  return false;
}

// Back to the last frame's state, then one physics step and one frame at a time until the
// witness crosses (a witness function: never a frame late).
bool PhysicsTrial::localiseCrossing(MoveState& st, bool frame_crossed) {
  if (!rendered_ || !st.frame_state) return true;
  const double before = st.last_w;
  w_.restoreState();
  for (int i = 0; i < frame_steps_; ++i) {
    w_.command(speed_ * rotated(st.v0, st.policy.at(w_.time() - t0_)));
    w_.step(1);
    const Witness sub = witness(st);
    if (crossed(before, sub)) return true;
    if (sub.lost) break;  // lost elsewhere: go on from here
  }
  return frame_crossed;
}

// Where P̂ is across a Type II step's target ray (the ray of the pixel the servo holds P̂'s
// image at), reckoned from the joints between fixes of P̂ on a known ray: the crossing that
// started the step (P̂ on the feature's ray), or a frame that saw P̂ (on its pixel's ray, at
// the exposure's instant, whose reading is kept for a second). Over the centimetres between
// fixes the reading's error changes by its growth (5 % on the arm) of the distance, where
// its absolute error (centimetres on the arm) would swamp the offset. A frame late, or with
// P̂ hidden behind the feature's corner right after the crossing (the arm carries on along
// the crossing step's direction for its response time: 0.009 across friction_vision's ray),
// the image says nothing; the joints still do.
namespace {
class CrossTrack {
 public:
  // The target ray is that of target_px; the feature's own ray, that of base_px, lies on
  // the hidden side of it.
  CrossTrack(const Camera2D& cam, double target_px, double base_px)
      : cam_(cam), direction_(cam.rayDirection(cam.fromPixel(target_px))),
        normal_(rotateCcw90(direction_)) {
    if (normal_.dot(cam.rayDirection(cam.fromPixel(base_px))) > 0) normal_ = -normal_;
  }
  // The unit normal of the target ray toward the clear side: the error's direction.
  const Vec2& normal() const { return normal_; }
  void record(double t, const Vec2& p) {
    history_.emplace_back(t, p);
    while (history_.front().first < t - 1.0) history_.pop_front();
  }
  // What the joints read at time t (the history's last reading by then).
  std::optional<Vec2> at(double t) const {
    for (auto it = history_.rbegin(); it != history_.rend(); ++it)
      if (it->first <= t + 1e-9) return it->second;
    return std::nullopt;
  }
  // P̂ on the ray of pixel `px` at time t, where the joints read `p` (at t from the history
  // when not given).
  void fix(double t, double px, std::optional<Vec2> p = std::nullopt) {
    if (!p) p = at(t);
    if (!p) return;
    anchor_ = *p;
    anchor_error_ = offset(px, *p);
  }
  // The signed distance from the target ray, at p's depth, of the ray of pixel px.
  double offset(double px, const Vec2& p) const {
    return (p - cam_.centre()).norm() * normal_.dot(cam_.rayDirection(cam_.fromPixel(px)));
  }
  // The signed distance of P̂ from the target ray along normal() where the joints read p.
  std::optional<double> error(const Vec2& p) const {
    if (!anchor_) return std::nullopt;
    return anchor_error_ + normal_.dot(p - *anchor_);
  }

 private:
  const Camera2D& cam_;
  Vec2 direction_, normal_;
  std::deque<std::pair<double, Vec2>> history_;
  std::optional<Vec2> anchor_;
  double anchor_error_ = 0.0;
};
}  // namespace

// Type II: hold P̂'s image at the feature's image while moving along the ray.
StepEnd PhysicsTrial::alongSurface(const PlanStep& s) {
  const int feature = featureIndex(scene_, s.surface);
  VISCON_CHECK(feature >= 0 && m_.camera, "Type II along an unknown surface");
  const double eta = rendered_ ? 0.0 : rng_.symmetric(visual_px_, 0.3);
  const Camera2D& cam = *model_camera_;
  // The servo holds P̂'s image inside the resolution band, 0.8 visual_px to the side whose
  // projection ray runs further before it meets an obstacle: the surface passes its
  // feature's corner, and a robot of any size would catch on it if the image were held on
  // the corner's own ray.
  const double base_px = feature_px_[static_cast<std::size_t>(feature)];
  const auto reach = [&](double px) {
    const Vec2 d = cam.rayDirection(cam.fromPixel(px));
    const auto hit = m_.obstacles.shoot(cam.centre(), d);
    return hit ? hit->t : std::numeric_limits<double>::infinity();
  };
  const double side = 0.8 * scene_.uncertainty.visual_px * m_.pixel_ratio;
  const double target_px =
      reach(base_px + side) >= reach(base_px - side) ? base_px + side : base_px - side;
  Vec2 correction = Vec2::Zero();
  MarkerTrack track;
  CrossTrack across(cam, target_px, base_px);
  const bool lags = w_.responseTime() > 0;
  const std::size_t k = static_cast<std::size_t>(running_ - 1);
  if (k > 0 && m_.plan.steps[k - 1].stop == StopOn::kCrossing && m_.plan.steps[k - 1].stop_surface == s.surface)
    across.fix(w_.time(), base_px, calibrated() + scene_.robot.point);  // P̂ on the feature's ray
  StepEnd end;
  while (!end.done) {
    if (overBudget(end)) break;
    if (lags) across.record(w_.time(), calibrated() + scene_.robot.point);
    if (ticks_ % frame_steps_ == 0) {
      if (!readMarker(track, eta)) {
        end.reason = FailureReason::kOutOfView;
        end.why = "lost P̂'s image at " + format(w_.position());
        break;
      }
      if (track.fresh()) {
        // Image error (metres on the image line) → a world correction ⊥ K at the depth of
        // the sensed position.
        const Vec2 sensed = this->sensed() + scene_.robot.point;
        const Projection pr = cam.project(sensed);
        const double err = cam.fromPixel(target_px) - cam.fromPixel(*track.px);
        correction = pr.ok() ? cam.correction(pr.image, err, m_.options.servo_gain) : Vec2::Zero();
        across.fix(exposure_, *track.px);
      } else if (const auto p = across.at(exposure_); p && lags) {
        // Not seen where the joints put P̂ clear of the feature's ray: it is behind it.
        if (const auto e = across.error(*p); e && *e > across.offset(base_px, *p))
          across.fix(exposure_, base_px);
      }
    }
    // P̂ hidden (behind the feature's corner, on the side the servo keeps it off): its
    // offset from the target ray reckoned from the joints since the last fix, nulled by a
    // PD law on the world's response time T (a world that lags: the arm): k_p = 4 / T, and
    // the sensed velocity across the ray cancelled (k_d = 1). Through the arm's 30 ms command
    // filter τ the error's poles are then real, τ s² + 2 s + k_p = 0: −12 and −54 /s,
    // where the image servo's 4 /s (held down by the camera's latency) took 0.3 s, the ten
    // frames P̂ may stay hidden, to bring it back from friction_vision's 0.009.
    if (!track.px && lags)
      if (const auto e = across.error(calibrated() + scene_.robot.point))
        correction = -(4.0 / w_.responseTime() * *e + across.normal().dot(w_.sensedVelocity())) *
                     across.normal();
    Vec2 dir = cam.rayDirection(cam.fromPixel(target_px));
    if (s.toward_camera) dir = -dir;
    w_.command(speed_ * dir + correction);
    advance();
    if (atBounds(end)) break;
    if (inContact()) end.done = true;
  }
  return end;
}

// Goal-driven vision + force (paper §5): push into the sensed normal, slide along the
// tangent toward the goal's image, stop (stick) where the image error vanishes.
StepEnd PhysicsTrial::visionForce(const PlanStep& s) {
  const Camera2D& cam = *model_camera_;
  // Done once P̂'s image is inside the goal's image interval (the pixels on the goal segment
  // for every allowed camera pose) by the image's error bound, visual_px in this image's
  // pixels; when that interval is empty, within a quarter pixel of its target. The servo
  // need not null the error: with friction μ its command stalls where gain × distance <
  // μ |v_n| (9 mm short with the arm's gain of 4 /s).
  const GoalImage goal = goalImage(m_, cam, s.expected_segments.front(), predicted_features_,
                                   feature_px_, [this]() -> const LineReading& { return measureFeatures(); });
  const double margin = visual_px_ * m_.pixel_ratio;
  const double tolerance = std::max(0.25, 0.5 * (goal.hi - goal.lo) - margin);
  const double eta = rendered_ ? 0.0 : rng_.symmetric(visual_px_, 0.3);
  const double tilt = std::abs(rng_.symmetric(theta_, 0.3));
  double tangential = 0.0;
  int lost = 0;
  Vec2 normal = filteredForce().norm() > 0 ? Vec2(filteredForce().normalized()) : Vec2(0, 1);
  MarkerTrack track;
  bool converged = false;  // the last image error measured is within the tolerance
  StepEnd end;
  while (!end.done) {
    if (overBudget(end)) break;
    const Vec2 f = filteredForce();
    // Contact lost for longer than the force filter's window, once the world has had its
    // response time to settle on this step's push (an arm landing at |v*| rebounds off the
    // surface for up to tens of milliseconds as the push begins).
    lost = f.norm() <= f_contact_ ? lost + 1 : 0;
    if (lost > window_ && w_.time() - t0_ >= w_.responseTime()) {
      end.reason = FailureReason::kLostContact;
      end.why = "lost the contact at " + format(w_.position());
      break;
    }
    // The last normal sensed in contact: a force under the contact threshold is noise, and
    // pushing "into" it would throw the tool off the surface.
    if (f.norm() > f_contact_) normal = f.normalized();
    const Vec2 t = rotateCcw90(normal);
    if (ticks_ % frame_steps_ == 0) {
      if (!readMarker(track, eta)) {
        end.reason = FailureReason::kOutOfView;
        end.why = "P̂ left the field of view at " + format(w_.position());
        break;
      }
      if (track.fresh()) {
        // dX'_I/ds along t at the sensed position: the image Jacobian.
        const Vec2 sensed = this->sensed() + scene_.robot.point;
        const double err = cam.fromPixel(goal.target) - cam.fromPixel(*track.px);
        const double dj = (cam.imageJacobian(sensed) * t)(0, 0);
        tangential = std::abs(dj) > 1e-12
                         ? std::clamp(m_.options.servo_gain * err / dj, -speed_, speed_)
                         : 0.0;
        converged = std::abs(*track.px - goal.target) < tolerance;
        if (converged) tangential = 0.0;
      }
    }
    // The force controller pushes into the contact, tilted by the control error.
    const Vec2 push = -rotated(normal, tangential >= 0 ? -tilt : tilt);
    w_.command(kVisionForcePush * speed_ * push + tangential * t);
    advance();
    if (atBounds(end)) break;
    if (converged && inContact() && stuck()) end.done = true;
  }
  return end;
}

namespace detail {

TrialResult runTrial(const PhysicsExecutor::Impl& m, ExecutionWorld& w, std::uint64_t seed,
                     std::uint64_t trial, bool record, bool trace, const StepEndHook* on_step_end) {
  return PhysicsTrial(m, w, seed, trial, record, trace, on_step_end).run();
}

}  // namespace detail
}  // namespace viscon::physics
