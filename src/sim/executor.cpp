#include "viscon/sim/executor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "image_model.h"
#include "trial_errors.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/planning/planner.h"
#include "vision_force.h"
#include "watch_geometry.h"

namespace viscon {

using sim_detail::distanceToSegment;
using sim_detail::RingSet;
using sim_detail::SplitMix64;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Is p within w of the segment both along it (past its ends) and across it: the closed
// rectangle the planner thickens a visual subgoal to (planner.cpp, thicken()).
bool inRectangle(const Vec2& p, const Segment& s, double w) {
  const Vec2 e = s.b - s.a;
  const double len = e.norm();
  if (len == 0.0) return (p - s.a).lpNorm<Eigen::Infinity>() <= w;
  const Vec2 t = e / len;
  const double along = (p - s.a).dot(t), across = std::abs(cross2(t, p - s.a));
  return along >= -w && along <= len + w && across <= w;
}

double distanceToSegments(const Vec2& p, const std::vector<Segment>& segments) {
  double d = kInf;
  for (const Segment& s : segments) d = std::min(d, distanceToSegment(p, s));
  return d;
}

std::string stepName(const PlanStep& s, int k) {
  std::string what = "step " + std::to_string(k) + " (";
  if (s.action == PlanStep::Action::kAlongSurface)
    what += std::string("Type II along ") + s.surface +
            (s.toward_camera ? " toward" : " away from") + " the camera";
  else if (s.action == PlanStep::Action::kVisualCompliant)
    what += "vision + force toward the goal's image";
  else
    what += "move " + format(s.velocity);
  switch (s.stop) {
    case StopOn::kContact:
      what += s.stop_normal.norm() > 0.0 ? " until contact with normal " + format(s.stop_normal)
                                         : " until contact";
      break;
    case StopOn::kStick:
      what += " until stick";
      break;
    case StopOn::kCrossing:
      what += " until crossing " + s.stop_surface;
      break;
    case StopOn::kRegion:
      what += " until sensed position in a region";
      break;
    case StopOn::kRelease:
      what += " until contact is lost";
      break;
  }
  return what + ")";
}

}  // namespace

std::string_view toString(FailureReason reason) {
  switch (reason) {
    case FailureReason::kStartNotFree:
      return "start_not_free";
    case FailureReason::kOutsideExpected:
      return "outside_expected";
    case FailureReason::kBounds:
      return "bounds";
    case FailureReason::kStuck:
      return "stuck";
    case FailureReason::kBudget:
      return "budget";
    case FailureReason::kMissedGoal:
      return "missed_goal";
    case FailureReason::kLostContact:
      return "lost_contact";
    case FailureReason::kOutOfView:
      return "out_of_view";
  }
  return "?";
}

bool ExecutorOptions::isValid(std::string* why) const {
  if (!(std::isfinite(inflate) && inflate > 0.0)) {
    if (why) *why = "inflate must be finite and > 0, got " + format(inflate);
    return false;
  }
  return run.isValid(why);
}

namespace {

struct PreparedStep {
  enum Kind { kContact, kStick, kCrossing, kRegion, kRelease, kAlong, kVisionForce };
  Kind kind = kContact;
  int number = 1;  // 1-based
  std::string name;
  MotionModel motion;              // the inflated cone
  std::optional<MotionTask> task;  // kContact, kStick, kRelease; kRegion: shifted per trial
  int feature = -1;                // kCrossing, kAlong
  bool toward_camera = false;      // kAlong
  Vec2 target = Vec2::Zero();      // kVisionForce: the goal's centre
  double band = 0.0;               // kCrossing: the surface's band half-width (K = 1)
  std::vector<Segment> expected;
  RingSet expected_region;
  RingSet stop_region;    // kRegion: Q
  RingSet next_preimage;  // kCrossing followed by a move: its preimage
};

}  // namespace

struct Executor::Impl {
  Impl(const Scene& s, const Plan& p, const ExecutorOptions& o)
      : scene(s), plan(p), options(o), problem(makeProblem(s)), world(problem.cspace) {}

  TrialResult run(std::uint64_t seed, bool record) const;
  // Runs one step from x with the given errors; false (r marked failed) when it fails.
  bool runStep(const PreparedStep& p, const Vec2& x, const std::optional<Contact>& contact,
               const StepErrors& errors, const RunOptions& run_options, TrialResult& r,
               Outcome& out) const;
  bool inTerminalSet(const PreparedStep& p, const Vec2& x, double slack = 0.0) const;
  double distanceToTerminalSet(const PreparedStep& p, const Vec2& x) const;

  Scene scene;
  Plan plan;
  ExecutorOptions options;
  PlanningProblem problem;
  ModelWorld world;
  std::optional<sim_detail::ImageModel> image;
  std::vector<PreparedStep> steps;
  double diagonal = 1.0;
  double tolerance = 0.0;  // 1e-7 × diagonal
  // Error bounds, inflated.
  double start_radius = 0.0, position = 0.0, normal = 0.0, visual_px = 0.0;
  std::vector<Segment> goal_segments;
  RingSet goal_region;
  // Per surface, the visible projection ray through the feature (image offset 0).
  std::vector<Segment> surface_rays;
};

Executor::Executor(const Scene& scene, const Plan& plan, const ExecutorOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("executor options: " + why);
  if (plan.scene != scene.name)
    throw InputError("the plan is for scene '" + plan.scene + "', not for scene '" + scene.name +
                     "'");
  if (plan.status != PlanStatus::kFound)
    throw InputError("the plan's status is '" + std::string(toString(plan.status)) +
                     "', not 'found': it has nothing to execute" +
                     (plan.message.empty() ? "" : " (" + plan.message + ")"));
  if (plan.steps.empty()) throw InputError("the plan has no steps");
  auto impl = std::make_unique<Impl>(scene, plan, options);
  Impl& m = *impl;
  const double K = options.inflate;
  const SceneUncertainty& u = scene.uncertainty;
  const Box& b = m.problem.cspace.bounds();
  m.diagonal = (b.hi() - b.lo()).norm();
  m.tolerance = 1e-7 * m.diagonal;
  m.start_radius = K * u.start_radius;
  m.position = K * u.position_sensing;
  m.normal = K * m.problem.normal_error;
  m.visual_px = K * u.visual_px;
  const double theta = K * m.problem.motion.cone_half_angle;
  if (!(theta < 0.5 * std::numbers::pi))
    throw InputError("inflate " + format(K) +
                     ": the control cone K θ = " + format(theta * 180.0 / std::numbers::pi) +
                     " degrees is not below 90 degrees; expected a smaller factor");
  m.goal_segments = m.problem.goal.segments;
  if (m.problem.goal_is_region) m.goal_region = RingSet(m.problem.goal.region);

  const auto uses = [&](Sensing s) {
    return std::find(plan.sensing.begin(), plan.sensing.end(), s) != plan.sensing.end();
  };
  std::string features;
  for (const SceneFeature& f : scene.features) features += (features.empty() ? "" : ", ") + f.name;
  const auto surfaceIndex = [&](const std::string& name, const std::string& where) {
    if (!scene.camera)
      throw InputError(where + ": uses surface '" + name + "', but the scene has no camera");
    const int f = [&] {
      for (std::size_t i = 0; i < m.problem.surfaces.size(); ++i)
        if (m.problem.surfaces[i].name == name) return static_cast<int>(i);
      return -1;
    }();
    if (f < 0)
      throw InputError(where + ": unknown surface '" + name + "'; the scene's features are " +
                       (features.empty() ? std::string("none") : features));
    if (!m.problem.surfaces[static_cast<std::size_t>(f)].in_view)
      throw InputError(where + ": surface '" + name + "' is not in the camera's view");
    if (!m.image) {
      m.image.emplace(scene);
      for (const CSpaceSurface& cs : m.problem.surfaces)
        m.surface_rays.push_back(
            m.image->raySegment(m.image->feature(cs.name), 0.0).value_or(cs.segment));
    }
    return f;
  };
  const auto require = [&](Sensing s, const std::string& where) {
    if (!uses(s))
      throw InputError(where + ": uses " + std::string(toString(s)) +
                       " sensing, which the plan's sensing does not list");
  };

  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    PreparedStep p;
    p.number = static_cast<int>(i + 1);
    p.name = stepName(s, p.number);
    const std::string where = "plan step " + std::to_string(p.number);
    if (s.expected_segments.empty() && s.expected_region.empty())
      throw InputError(where + ": no expected set (expected.segments or expected.region)");
    p.expected = s.expected_segments;
    if (!s.expected_region.empty()) p.expected_region = RingSet(s.expected_region);
    p.motion = m.problem.motion;
    p.motion.cone_half_angle = theta;
    p.motion.velocity = s.velocity;
    Termination term;
    term.on = s.stop;
    if (s.action == PlanStep::Action::kVisualCompliant) {
      require(Sensing::kVision, where);
      require(Sensing::kForce, where);
      if (s.stop != StopOn::kStick || s.expected_segments.empty())
        throw InputError(where + ": goal-driven vision + force ends on stick in expected segments");
      if (!scene.camera) throw InputError(where + ": vision + force, but the scene has no camera");
      if (!m.image) m.image.emplace(scene);
      p.kind = PreparedStep::kVisionForce;
      p.target = 0.5 * (s.expected_segments.front().a + s.expected_segments.front().b);
      if (std::isnan(m.image->image(p.target)))
        throw InputError(where + ": the goal " + format(p.target) + " is not in the camera's view");
      m.steps.push_back(std::move(p));
      continue;
    }
    if (s.action == PlanStep::Action::kAlongSurface) {
      require(Sensing::kVision, where);
      require(Sensing::kForce, where);
      if (s.stop != StopOn::kContact)
        throw InputError(where + ": a Type II motion along a surface ends on contact only");
      p.kind = PreparedStep::kAlong;
      p.feature = surfaceIndex(s.surface, where);
      p.toward_camera = s.toward_camera;
      m.steps.push_back(std::move(p));
      continue;
    }
    p.motion.validate();
    switch (s.stop) {
      case StopOn::kContact:
      case StopOn::kStick:
        require(Sensing::kForce, where);
        p.kind = s.stop == StopOn::kStick ? PreparedStep::kStick : PreparedStep::kContact;
        term.normal = s.stop_normal;
        term.normal_cone = s.stop_normal_cone;
        term.normal_error = m.problem.normal_error;
        p.task.emplace(m.world, p.motion, term, Goal{});
        break;
      case StopOn::kCrossing:
        require(Sensing::kVision, where);
        p.kind = PreparedStep::kCrossing;
        p.feature = surfaceIndex(s.stop_surface, where);
        p.band = m.problem.surfaces[static_cast<std::size_t>(p.feature)].band_half_width;
        if (i + 1 < plan.steps.size() && plan.steps[i + 1].action == PlanStep::Action::kMove &&
            !plan.steps[i + 1].preimage.empty())
          p.next_preimage = RingSet(plan.steps[i + 1].preimage);
        break;
      case StopOn::kRegion:
        require(Sensing::kPosition, where);
        if (s.stop_region.empty())
          throw InputError(where + ": the position predicate has no region");
        p.kind = PreparedStep::kRegion;
        p.stop_region = RingSet(s.stop_region);
        term.region = s.stop_region;
        p.task.emplace(m.world, p.motion, term, Goal{});
        break;
      case StopOn::kRelease:
        require(Sensing::kForce, where);
        if (s.expected_region.empty())
          throw InputError(where +
                           ": a release step ends in a region (expected.region: the lift-off "
                           "set widened by the travel)");
        p.kind = PreparedStep::kRelease;
        p.task.emplace(m.world, p.motion, term, Goal{});
        break;
    }
    m.steps.push_back(std::move(p));
  }
  impl_ = std::move(impl);
}

Executor::~Executor() = default;
Executor::Executor(Executor&&) noexcept = default;
Executor& Executor::operator=(Executor&&) noexcept = default;

const Scene& Executor::scene() const {
  return impl_->scene;
}
const Plan& Executor::plan() const {
  return impl_->plan;
}
const ExecutorOptions& Executor::options() const {
  return impl_->options;
}
const ModelWorld& Executor::world() const {
  return impl_->world;
}

std::uint64_t Executor::trialSeed(std::uint64_t seed, std::uint64_t trial) {
  return sim_detail::mix(seed, trial);
}

TrialResult Executor::runTrial(std::uint64_t seed, std::uint64_t trial, bool record_path) const {
  return impl_->run(trialSeed(seed, trial), record_path);
}

bool Executor::Impl::inTerminalSet(const PreparedStep& p, const Vec2& x, double slack) const {
  const double tol = tolerance + slack;
  switch (p.kind) {
    case PreparedStep::kCrossing: {
      const double w = 2.0 * p.band + tol;
      for (const Segment& s : p.expected)
        if (inRectangle(x, s, w)) return true;
      return !p.next_preimage.empty() && p.next_preimage.containsWithin(x, tol);
    }
    case PreparedStep::kRegion:
      // Q = P ⊖ ε fires somewhere in Q ⊕ ε ⊆ P (DESIGN §6, subgoals).
      return p.expected_region.containsWithin(x, tol) ||
             p.stop_region.containsWithin(x, problem.position_sensing + tol);
    default:
      return distanceToSegments(x, p.expected) <= tol ||
             p.expected_region.containsWithin(x, tol);
  }
}

bool Executor::inTerminalSet(int step, const Vec2& x, double slack) const {
  VISCON_CHECK(step >= 0 && step < static_cast<int>(impl_->steps.size()), "step out of range");
  return impl_->inTerminalSet(impl_->steps[static_cast<std::size_t>(step)], x, slack);
}

double Executor::distanceToTerminalSet(int step, const Vec2& x) const {
  VISCON_CHECK(step >= 0 && step < static_cast<int>(impl_->steps.size()), "step out of range");
  return impl_->distanceToTerminalSet(impl_->steps[static_cast<std::size_t>(step)], x);
}

bool Executor::inGoal(const Vec2& x, double slack) const {
  const Impl& m = *impl_;
  return m.problem.goal_is_region ? m.goal_region.containsWithin(x, m.tolerance + slack)
                                  : distanceToSegments(x, m.goal_segments) <= m.tolerance + slack;
}

Vec2 Executor::startCentre() const {
  return impl_->problem.start;
}

double Executor::startRadius() const {
  return impl_->start_radius;
}

double Executor::Impl::distanceToTerminalSet(const PreparedStep& p, const Vec2& x) const {
  double d = distanceToSegments(x, p.expected);
  if (!p.expected_region.empty())
    d = std::min(d, p.expected_region.locate(x) != Containment::kOutside
                        ? 0.0
                        : p.expected_region.distance(x));
  return d;
}

TrialResult Executor::Impl::run(std::uint64_t seed, bool record) const {
  SplitMix64 rng(seed);
  TrialResult r;
  RunOptions run_options = options.run;
  run_options.record_path = record;
  Vec2 x = problem.start + rng.inDisc(start_radius, 0.2);
  std::optional<Contact> contact;  // unknown at the start: located exactly
  if (record) r.path.push_back(x);
  if (world.locate(x) == Containment::kOutside)
    return r.failed(1, FailureReason::kStartNotFree, x, x,
                "the start " + format(x) + ", drawn in the start ball of radius " +
                    format(start_radius) + ", is not in free space");

  for (const PreparedStep& p : steps) {
    // The position sensor's error at the end of this step (for the report and kRegion).
    StepErrors errors;
    errors.position = rng.inDisc(position, 0.3);
    std::optional<sim_detail::TrialPolicy> policy;
    std::optional<sim_detail::TrialNormalSensor> sensor;
    switch (p.kind) {
      case PreparedStep::kContact:
      case PreparedStep::kStick:
      case PreparedStep::kRegion:
      case PreparedStep::kRelease:
        policy.emplace(rng, world, p.motion.unitVelocity(), p.motion.cone_half_angle, diagonal);
        sensor.emplace(rng.next(), normal);
        errors.normal_sensor = &*sensor;
        break;
      case PreparedStep::kCrossing:
        policy.emplace(rng, world, p.motion.unitVelocity(), p.motion.cone_half_angle, diagonal);
        errors.image_px = rng.symmetric(visual_px, 0.3);
        break;
      case PreparedStep::kAlong:
        errors.image_px = rng.symmetric(visual_px, 0.3);
        break;
      case PreparedStep::kVisionForce:
        errors.image_px = rng.symmetric(visual_px, 0.3);
        errors.tilt = std::abs(rng.symmetric(p.motion.cone_half_angle, 0.3));
        break;
    }
    if (policy) errors.policy = &*policy;
    Outcome out;
    if (!runStep(p, x, contact, errors, run_options, r, out)) return r;
    x = out.point;
    contact = out.contact;
  }
  const bool in_goal = problem.goal_is_region ? goal_region.containsWithin(x, tolerance)
                                              : distanceToSegments(x, goal_segments) <= tolerance;
  if (!in_goal)
    return r.failed(
        static_cast<int>(steps.size()), FailureReason::kMissedGoal, x, x,
        "the last step ended at " + format(x) + ", in its expected set but not in the goal");
  r.success = true;
  r.point = x;
  r.sensed = x;
  return r;
}

bool Executor::Impl::runStep(const PreparedStep& p, const Vec2& x,
                             const std::optional<Contact>& contact, const StepErrors& errors,
                             const RunOptions& run_options, TrialResult& r, Outcome& out) const {
  const bool record = run_options.record_path;
  const Vec2 e = errors.position;
  const bool images = p.kind == PreparedStep::kCrossing || p.kind == PreparedStep::kAlong ||
                      p.kind == PreparedStep::kVisionForce;
  const double eta = images ? errors.image_px : std::numeric_limits<double>::quiet_NaN();
  VelocityPolicy* policy = nullptr;
  ConstantPolicy commanded(0.0);
  if (p.kind != PreparedStep::kAlong && p.kind != PreparedStep::kVisionForce)
    policy = errors.policy ? errors.policy : &commanded;
  std::optional<sim_detail::ServoOutcome> servo;
  RunContext context;
  context.contact = contact;
  switch (p.kind) {
    case PreparedStep::kContact:
    case PreparedStep::kStick:
    case PreparedStep::kRegion:
    case PreparedStep::kRelease:
      context.normal_sensor = errors.normal_sensor;
      out = p.kind == PreparedStep::kRegion
                ? p.task->shiftedWatch(-e).run(x, *policy, run_options, context)
                : p.task->run(x, *policy, run_options, context);
      break;
    case PreparedStep::kCrossing: {
      Termination term;
      term.on = StopOn::kCrossing;
      const std::optional<Segment> seg = image->raySegment(p.feature, eta);
      if (seg) term.crossings.push_back(*seg);
      // Where the ray at offset η is hidden but the feature's own ray is not (beyond an
      // occluding feature, one side of the band is hidden), P̂ vanishes or appears at the
      // feature's image as it crosses that ray: the crossing is seen there, exactly.
      const Segment& exact = surface_rays[static_cast<std::size_t>(p.feature)];
      const double reach = seg ? (seg->b - exact.a).norm() : 0.0;
      const Vec2 along = exact.b - exact.a;
      const double length = along.norm();
      if (length > 0.0 && reach < length - tolerance)
        term.crossings.push_back({exact.a + (reach / length) * along, exact.b});
      const MotionTask task(world, p.motion, term, Goal{});
      out = task.run(x, *policy, run_options, context);
      break;
    }
    case PreparedStep::kAlong: {
      // The servo's line: from x (image offset η0) to where the ray at offset η1 first meets
      // the boundary, moving away from or toward the camera.
      const Vec2 c = image->centre();
      const Vec2 dir = image->rayDirection(p.feature, eta);
      const Vec2 sense = p.toward_camera ? Vec2(-dir) : dir;
      Vec2 heading = Vec2::Zero();
      const Vec2 p1 = c + dir * (x - c).norm();
      if (world.locate(p1) != Containment::kOutside)
        if (const auto hit = world.shoot(p1, sense)) heading = hit->point - x;
      if (!(heading.norm() > tolerance)) {
        // Fall back on the projection ray through x itself (image offset held at η0).
        heading = (x - c).normalized();
        if (p.toward_camera) heading = -heading;
      }
      MotionModel m = p.motion;
      m.velocity = heading;
      m.cone_half_angle = 0.0;
      Termination term;
      term.on = StopOn::kContact;
      const MotionTask task(world, m, term, Goal{});
      ConstantPolicy straight(0.0);
      out = task.run(x, straight, run_options, context);
      break;
    }
    case PreparedStep::kVisionForce: {
      const double tilt = errors.tilt;
      const Contact at = contact ? *contact : world.contactAt(x);
      servo = sim_detail::runVisionForce(world, *image, p.target, x, at, eta, tilt,
                                         p.motion.friction, record);
      break;
    }
  }
  if (servo) {
    out.point = servo->point;
    out.contact = servo->contact;
    out.path = std::move(servo->path);
    out.status = servo->kind == sim_detail::ServoOutcome::kBounds ? RunStatus::kBounds
                                                                  : RunStatus::kOutsideGoal;
  }
  if (record) {
    if (!out.path.empty()) r.path.insert(r.path.end(), out.path.begin() + 1, out.path.end());
    r.step_ends.push_back(out.point);
  }
  const Vec2 sensed = out.point + e;
  // What was sensed and drawn, for the failure report only.
  const auto seen = [&] {
    std::string text = " (sensed position " + format(sensed);
    if (p.kind == PreparedStep::kRegion) text += ", position error " + format(e);
    if (!std::isnan(eta))
      text += (p.kind == PreparedStep::kAlong ? ", servo image error " : ", image error ") +
              format(eta) + " px";
    if (policy) text += ", policy " + policy->describe();
    return text + ")";
  };
  const auto fail = [&](FailureReason why, const Vec2& at, std::string what) {
    r.failed(p.number, why, at, sensed, std::move(what));
    return false;
  };
  if (servo && servo->kind == sim_detail::ServoOutcome::kNotInContact)
    return fail(FailureReason::kLostContact, out.point,
                p.name + " started in free space at " + format(out.point) +
                    ": there is no contact to keep" + seen());
  if (servo && servo->kind == sim_detail::ServoOutcome::kLostContact)
    return fail(FailureReason::kLostContact, out.point,
                p.name + " reached the convex corner " + format(out.point) +
                    ", where it would lose contact" + seen());
  if (servo && servo->kind == sim_detail::ServoOutcome::kOutOfView)
    return fail(FailureReason::kOutOfView, out.point,
                p.name + ": P̂ left the field of view at " + format(out.point) + seen());
  switch (out.status) {
    case RunStatus::kGoal:
    case RunStatus::kOutsideGoal:
      break;
    case RunStatus::kBounds:
      return fail(FailureReason::kBounds, out.point,
                  p.name + " touched the workspace bounds at " + format(out.point) + seen());
    case RunStatus::kStuck:
      return fail(FailureReason::kStuck, out.point,
                  p.name + " stuck at " + format(out.point) + seen());
    case RunStatus::kBudget:
      return fail(FailureReason::kBudget, out.point,
                  p.name + " ran out of its event budget at " + format(out.point) + seen());
    case RunStatus::kInvalidStart:
      return fail(FailureReason::kStartNotFree, out.point,
                  p.name + " started outside free space at " + format(out.point) + seen());
  }
  if (!inTerminalSet(p, out.point))
    return fail(FailureReason::kOutsideExpected, out.point,
                p.name + " ended at " + format(out.point) + ", " +
                    format(distanceToTerminalSet(p, out.point)) + " from its expected set" +
                    seen());
  return true;
}

TrialResult Executor::runStep(int step, const Vec2& x, const StepErrors& errors,
                              std::optional<Contact> contact, bool record_path) const {
  const Impl& m = *impl_;
  VISCON_CHECK(step >= 0 && step < static_cast<int>(m.steps.size()), "step out of range");
  const PreparedStep& p = m.steps[static_cast<std::size_t>(step)];
  TrialResult r;
  RunOptions run_options = m.options.run;
  run_options.record_path = record_path;
  if (record_path) r.path.push_back(x);
  if (!contact && m.world.locate(x) == Containment::kOutside)
    return r.failed(p.number, FailureReason::kStartNotFree, x, x,
                    p.name + " starts at " + format(x) + ", which is not in free space");
  Outcome out;
  if (!m.runStep(p, x, contact, errors, run_options, r, out)) return r;
  r.success = true;
  r.point = out.point;
  r.sensed = out.point + errors.position;
  return r;
}

}  // namespace viscon
