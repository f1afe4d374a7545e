#include "viscon/sim/executor.h"

#include <cmath>
#include <limits>
#include <optional>

#include "image_model.h"
#include "trial_errors.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/sim/cone_policy.h"
#include "vision_force.h"

namespace viscon {

using sim_detail::SplitMix64;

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

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// How one step's run ended, before the check against its terminal set.
struct StepRun {
  Outcome out;
  std::optional<sim_detail::ServoOutcome::Kind> servo;  // vision + force's own ending
};

}  // namespace

struct Executor::Impl {
  Impl(const Scene& s, const Plan& p, const ExecutorOptions& o);

  TrialResult run(std::uint64_t seed, bool record) const;
  // The errors of step p, drawn from the trial's generator in a fixed order (position, then
  // the step kind's own); the policy and the sensor they point to live in `policy`, `sensor`.
  StepErrors drawErrors(SplitMix64& rng, const PreparedStep& p,
                        std::optional<ConePolicy>& policy,
                        std::optional<sim_detail::TrialNormalSensor>& sensor) const;
  // Runs one step from x with the given errors; false (r marked failed) when it fails.
  bool runStep(const PreparedStep& p, const Vec2& x, const std::optional<Contact>& contact,
               const StepErrors& errors, const RunOptions& run_options, TrialResult& r,
               Outcome& out) const;
  // One runner per kind of step.
  Outcome runGuardedMove(const PreparedStep& p, const Vec2& x, VelocityPolicy& policy,
                         const StepErrors& errors, const RunOptions& run_options,
                         RunContext context) const;
  Outcome runCrossing(const PreparedStep& p, const Vec2& x, VelocityPolicy& policy, double eta,
                      const RunOptions& run_options, const RunContext& context) const;
  Outcome runAlong(const PreparedStep& p, const Vec2& x, double eta, const RunOptions& run_options,
                   const RunContext& context) const;
  StepRun runVisionForce(const PreparedStep& p, const Vec2& x,
                         const std::optional<Contact>& contact, double eta, double tilt,
                         bool record) const;
  // The check after a step: false (r marked failed) unless it ended on its predicate in its
  // terminal set.
  bool check(const PreparedStep& p, const StepRun& s, const Vec2& e, double eta,
             const VelocityPolicy* policy, TrialResult& r) const;

  PreparedPlan prepared;
  ExecutorOptions options;
  ModelWorld world;
  std::optional<sim_detail::ImageModel> image;
  // Per surface, the visible projection ray through the feature (image offset 0).
  std::vector<Segment> surface_rays;
  // Per step: the model world's motion of a guarded move with a fixed predicate (kContact,
  // kStick, kRelease; kRegion: shifted by the position error per trial).
  std::vector<std::optional<MotionTask>> tasks;
};

Executor::Impl::Impl(const Scene& s, const Plan& p, const ExecutorOptions& o)
    : prepared(s, p, o.inflate), options(o), world(prepared.problem().cspace) {
  const std::vector<PreparedStep>& steps = prepared.steps();
  bool images = false;
  for (const PreparedStep& step : steps) {
    images = images || usesImages(step.kind);
    const bool fixed = step.kind == StepKind::kContact || step.kind == StepKind::kStick ||
                       step.kind == StepKind::kRegion || step.kind == StepKind::kRelease;
    tasks.emplace_back();
    if (fixed) tasks.back().emplace(world, step.motion, step.termination, Goal{});
  }
  if (!images) return;
  image.emplace(s);
  for (const CSpaceSurface& cs : prepared.problem().surfaces)
    surface_rays.push_back(image->raySegment(image->feature(cs.name), 0.0).value_or(cs.segment));
}

Executor::Executor(const Scene& scene, const Plan& plan, const ExecutorOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("executor options: " + why);
  impl_ = std::make_unique<Impl>(scene, plan, options);
}

Executor::~Executor() = default;
Executor::Executor(Executor&&) noexcept = default;
Executor& Executor::operator=(Executor&&) noexcept = default;

const Scene& Executor::scene() const {
  return impl_->prepared.scene();
}
const Plan& Executor::plan() const {
  return impl_->prepared.plan();
}
const ExecutorOptions& Executor::options() const {
  return impl_->options;
}
const ModelWorld& Executor::world() const {
  return impl_->world;
}
const PreparedPlan& Executor::prepared() const {
  return impl_->prepared;
}

std::uint64_t Executor::trialSeed(std::uint64_t seed, std::uint64_t trial) {
  return sim_detail::mix(seed, trial);
}

TrialResult Executor::runTrial(std::uint64_t seed, std::uint64_t trial, bool record_path) const {
  return impl_->run(trialSeed(seed, trial), record_path);
}

bool Executor::inTerminalSet(int step, const Vec2& x, double slack) const {
  return impl_->prepared.inTerminalSet(step, x, slack);
}

double Executor::distanceToTerminalSet(int step, const Vec2& x) const {
  return impl_->prepared.distanceToTerminalSet(step, x);
}

bool Executor::inGoal(const Vec2& x, double slack) const {
  return impl_->prepared.inGoal(x, slack);
}

Vec2 Executor::startCentre() const {
  return impl_->prepared.startCentre();
}

double Executor::startRadius() const {
  return impl_->prepared.startRadius();
}

TrialResult Executor::Impl::run(std::uint64_t seed, bool record) const {
  SplitMix64 rng(seed);
  TrialResult r;
  RunOptions run_options = options.run;
  run_options.record_path = record;
  const double start_radius = prepared.startRadius();
  Vec2 x = prepared.startCentre() + rng.inDisc(start_radius, 0.2);
  std::optional<Contact> contact;  // unknown at the start: located exactly
  if (record) r.path.push_back(x);
  if (world.locate(x) == Containment::kOutside)
    return r.failed(1, FailureReason::kStartNotFree, x, x,
                    "the start " + format(x) + ", drawn in the start ball of radius " +
                        format(start_radius) + ", is not in free space");
  for (const PreparedStep& p : prepared.steps()) {
    std::optional<ConePolicy> policy;
    std::optional<sim_detail::TrialNormalSensor> sensor;
    const StepErrors errors = drawErrors(rng, p, policy, sensor);
    Outcome out;
    if (!runStep(p, x, contact, errors, run_options, r, out)) return r;
    x = out.point;
    contact = out.contact;
  }
  if (!prepared.inGoal(x))
    return r.failed(
        static_cast<int>(prepared.steps().size()), FailureReason::kMissedGoal, x, x,
        "the last step ended at " + format(x) + ", in its expected set but not in the goal");
  r.success = true;
  r.point = x;
  r.sensed = x;
  return r;
}

StepErrors Executor::Impl::drawErrors(SplitMix64& rng, const PreparedStep& p,
                                      std::optional<ConePolicy>& policy,
                                      std::optional<sim_detail::TrialNormalSensor>& sensor) const {
  const TrialErrorBounds& bounds = prepared.errors();
  const double diagonal = prepared.diagonal();
  // The position sensor's error at the end of this step (for the report and kRegion).
  StepErrors errors;
  errors.position = rng.inDisc(bounds.position, 0.3);
  switch (p.kind) {
    case StepKind::kContact:
    case StepKind::kStick:
    case StepKind::kRegion:
    case StepKind::kRelease:
      policy.emplace(rng, p.motion.unitVelocity(), p.motion.cone_half_angle, diagonal);
      sensor.emplace(rng.next(), bounds.normal);
      errors.normal_sensor = &*sensor;
      break;
    case StepKind::kCrossing:
      policy.emplace(rng, p.motion.unitVelocity(), p.motion.cone_half_angle, diagonal);
      errors.image_px = rng.symmetric(bounds.visual_px, 0.3);
      break;
    case StepKind::kAlong:
      errors.image_px = rng.symmetric(bounds.visual_px, 0.3);
      break;
    case StepKind::kVisionForce:
      errors.image_px = rng.symmetric(bounds.visual_px, 0.3);
      errors.tilt = std::abs(rng.symmetric(p.motion.cone_half_angle, 0.3));
      break;
  }
  if (policy) errors.policy = &*policy;
  return errors;
}

bool Executor::Impl::runStep(const PreparedStep& p, const Vec2& x,
                             const std::optional<Contact>& contact, const StepErrors& errors,
                             const RunOptions& run_options, TrialResult& r, Outcome& out) const {
  const double eta = usesImages(p.kind) ? errors.image_px : kNaN;
  const bool moves = p.kind != StepKind::kAlong && p.kind != StepKind::kVisionForce;
  ConstantPolicy commanded(0.0);
  VelocityPolicy* policy = moves ? (errors.policy ? errors.policy : &commanded) : nullptr;
  RunContext context;
  context.contact = contact;
  StepRun s;
  switch (p.kind) {
    case StepKind::kContact:
    case StepKind::kStick:
    case StepKind::kRegion:
    case StepKind::kRelease:
      s.out = runGuardedMove(p, x, *policy, errors, run_options, context);
      break;
    case StepKind::kCrossing:
      s.out = runCrossing(p, x, *policy, eta, run_options, context);
      break;
    case StepKind::kAlong:
      s.out = runAlong(p, x, eta, run_options, context);
      break;
    case StepKind::kVisionForce:
      s = runVisionForce(p, x, contact, eta, errors.tilt, run_options.record_path);
      break;
  }
  if (run_options.record_path) {
    if (!s.out.path.empty()) r.path.insert(r.path.end(), s.out.path.begin() + 1, s.out.path.end());
    r.step_ends.push_back(s.out.point);
  }
  const bool ok = check(p, s, errors.position, eta, policy, r);
  out = std::move(s.out);
  return ok;
}

// A guarded move with a fixed predicate; a position step watches "x + e ∈ Q" as "x ∈ Q − e".
Outcome Executor::Impl::runGuardedMove(const PreparedStep& p, const Vec2& x,
                                       VelocityPolicy& policy, const StepErrors& errors,
                                       const RunOptions& run_options, RunContext context) const {
  const MotionTask& task = *tasks[static_cast<std::size_t>(p.number - 1)];
  context.normal_sensor = errors.normal_sensor;
  return p.kind == StepKind::kRegion
             ? task.shiftedWatch(-errors.position).run(x, policy, run_options, context)
             : task.run(x, policy, run_options, context);
}

// A guarded move until the sensed image of P̂ crosses the feature's: the projection ray at
// image offset η is the witness.
Outcome Executor::Impl::runCrossing(const PreparedStep& p, const Vec2& x, VelocityPolicy& policy,
                                    double eta, const RunOptions& run_options,
                                    const RunContext& context) const {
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
  if (length > 0.0 && reach < length - prepared.tolerance())
    term.crossings.push_back({exact.a + (reach / length) * along, exact.b});
  const MotionTask task(world, p.motion, term, Goal{});
  return task.run(x, policy, run_options, context);
}

// Type II: the servo's line from x (image offset η0) to where the ray at offset η1 first
// meets the boundary, moving away from or toward the camera, until contact.
Outcome Executor::Impl::runAlong(const PreparedStep& p, const Vec2& x, double eta,
                                 const RunOptions& run_options, const RunContext& context) const {
  const Vec2 c = image->centre();
  const Vec2 dir = image->rayDirection(p.feature, eta);
  const Vec2 sense = p.toward_camera ? Vec2(-dir) : dir;
  Vec2 heading = Vec2::Zero();
  const Vec2 p1 = c + dir * (x - c).norm();
  if (world.locate(p1) != Containment::kOutside)
    if (const auto hit = world.shoot(p1, sense)) heading = hit->point - x;
  if (!(heading.norm() > prepared.tolerance())) {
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
  return task.run(x, straight, run_options, context);
}

StepRun Executor::Impl::runVisionForce(const PreparedStep& p, const Vec2& x,
                                       const std::optional<Contact>& contact, double eta,
                                       double tilt, bool record) const {
  const Contact at = contact ? *contact : world.contactAt(x);
  sim_detail::ServoOutcome servo = sim_detail::runVisionForce(
      world, *image, p.target, x, at, eta, tilt, p.motion.friction, record);
  StepRun s;
  s.out.point = servo.point;
  s.out.contact = servo.contact;
  s.out.path = std::move(servo.path);
  s.out.status = servo.kind == sim_detail::ServoOutcome::kBounds ? RunStatus::kBounds
                                                                  : RunStatus::kOutsideGoal;
  s.servo = servo.kind;
  return s;
}

bool Executor::Impl::check(const PreparedStep& p, const StepRun& s, const Vec2& e, double eta,
                           const VelocityPolicy* policy, TrialResult& r) const {
  const Outcome& out = s.out;
  const Vec2 sensed = out.point + e;
  // What was sensed and drawn, for the failure report only.
  const auto seen = [&] {
    std::string text = " (sensed position " + format(sensed);
    if (p.kind == StepKind::kRegion) text += ", position error " + format(e);
    if (!std::isnan(eta))
      text += (p.kind == StepKind::kAlong ? ", servo image error " : ", image error ") +
              format(eta) + " px";
    if (policy) text += ", policy " + policy->describe();
    return text + ")";
  };
  const auto fail = [&](FailureReason why, std::string what) {
    r.failed(p.number, why, out.point, sensed, p.name + what + seen());
    return false;
  };
  const auto at = [&] { return format(out.point); };  // failures only: formatting costs
  using Servo = sim_detail::ServoOutcome;
  if (s.servo == Servo::kNotInContact)
    return fail(FailureReason::kLostContact,
                " started in free space at " + at() + ": there is no contact to keep");
  if (s.servo == Servo::kLostContact)
    return fail(FailureReason::kLostContact,
                " reached the convex corner " + at() + ", where it would lose contact");
  if (s.servo == Servo::kOutOfView)
    return fail(FailureReason::kOutOfView, ": P̂ left the field of view at " + at());
  switch (out.status) {
    case RunStatus::kGoal:
    case RunStatus::kOutsideGoal:
      break;
    case RunStatus::kBounds:
      return fail(FailureReason::kBounds, " touched the workspace bounds at " + at());
    case RunStatus::kStuck:
      return fail(FailureReason::kStuck, " stuck at " + at());
    case RunStatus::kBudget:
      return fail(FailureReason::kBudget, " ran out of its event budget at " + at());
    case RunStatus::kInvalidStart:
      return fail(FailureReason::kStartNotFree, " started outside free space at " + at());
  }
  const int index = p.number - 1;
  if (!prepared.inTerminalSet(index, out.point))
    return fail(FailureReason::kOutsideExpected,
                " ended at " + at() + ", " + format(prepared.distanceToTerminalSet(index, out.point)) +
                    " from its expected set");
  return true;
}

TrialResult Executor::runStep(int step, const Vec2& x, const StepErrors& errors,
                              std::optional<Contact> contact, bool record_path) const {
  const Impl& m = *impl_;
  const std::vector<PreparedStep>& steps = m.prepared.steps();
  VISCON_CHECK(step >= 0 && step < static_cast<int>(steps.size()), "step out of range");
  const PreparedStep& p = steps[static_cast<std::size_t>(step)];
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
