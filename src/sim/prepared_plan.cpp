#include "viscon/sim/prepared_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "image_model.h"
#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "watch_geometry.h"

namespace viscon {

using sim_detail::distanceToSegment;
using sim_detail::RingSet;

std::string describeAction(const PlanStep& s) {
  switch (s.action) {
    case PlanStep::Action::kMove:
      return "move v* = " + format(s.velocity);
    case PlanStep::Action::kVisualCompliant:
      return "goal-driven vision + force: keep the contact, drive P\u0302's image to the goal's";
    case PlanStep::Action::kAlongSurface:
      break;
  }
  return std::string("Type II along surface ") + s.surface +
         (s.toward_camera ? " toward" : " away from") + " the camera";
}

std::string describeTermination(const PlanStep& s) {
  switch (s.stop) {
    case StopOn::kContact:
      return s.stop_normal.norm() > 0 ? "contact with sensed normal " + format(s.stop_normal)
                                      : "first contact";
    case StopOn::kStick:
      return "sticking";
    case StopOn::kCrossing:
      return "crossing visual surface " + s.stop_surface;
    case StopOn::kRegion:
      return "sensed position in a region";
    case StopOn::kRelease:
      return "contact is lost";
  }
  return "?";
}

bool usesImages(StepKind kind) {
  return kind == StepKind::kCrossing || kind == StepKind::kAlong || kind == StepKind::kVisionForce;
}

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

// The plan as a whole: for this scene, found, with steps.
void checkPlan(const Scene& scene, const Plan& plan) {
  if (plan.scene != scene.name)
    throw InputError("the plan is for scene '" + plan.scene + "', not for scene '" + scene.name +
                     "'");
  if (plan.status != PlanStatus::kFound)
    throw InputError("the plan's status is '" + std::string(toString(plan.status)) +
                     "', not 'found': it has nothing to execute" +
                     (plan.message.empty() ? "" : " (" + plan.message + ")"));
  if (plan.steps.empty()) throw InputError("the plan has no steps");
}

TrialErrorBounds inflatedBounds(const Scene& scene, const PlanningProblem& problem, double K) {
  if (!(std::isfinite(K) && K > 0.0))
    throw InputError("inflate must be finite and > 0, got " + format(K));
  TrialErrorBounds e;
  e.inflate = K;
  e.start_radius = K * scene.uncertainty.start_radius;
  e.cone_half_angle = K * problem.motion.cone_half_angle;
  e.position = K * scene.uncertainty.position_sensing;
  e.normal = K * problem.normal_error;
  e.visual_px = K * scene.uncertainty.visual_px;
  if (!(e.cone_half_angle < 0.5 * std::numbers::pi))
    throw InputError("inflate " + format(K) + ": the control cone K θ = " +
                     format(e.cone_half_angle * 180.0 / std::numbers::pi) +
                     " degrees is not below 90 degrees; expected a smaller factor");
  return e;
}

}  // namespace

struct PreparedPlan::Impl {
  Impl(const Scene& s, const Plan& p) : scene(s), plan(p), problem(makeProblem(s)) {}

  // The terminal set of one step, as exact rings.
  struct Sets {
    std::vector<Segment> expected;
    RingSet expected_region;
    RingSet stop_region;    // kRegion: Q
    RingSet next_preimage;  // kCrossing followed by a move: its preimage
  };

  Scene scene;
  Plan plan;
  PlanningProblem problem;
  TrialErrorBounds errors;
  std::vector<PreparedStep> steps;
  std::vector<Sets> sets;
  double diagonal = 1.0;
  double tolerance = 0.0;  // 1e-7 × diagonal
  std::vector<Segment> goal_segments;
  RingSet goal_region;
};

namespace {

// Checks and classifies the plan's steps one by one (PreparedPlan's constructor).
class StepPreparer {
 public:
  explicit StepPreparer(PreparedPlan::Impl& m) : m_(m) {
    for (const SceneFeature& f : m.scene.features)
      features_ += (features_.empty() ? "" : ", ") + f.name;
  }
  void prepare(std::size_t i);

 private:
  void require(Sensing s) const;
  int surfaceIndex(const std::string& name) const;
  void prepareVisionForce(const PlanStep& s, PreparedStep& p);
  void prepareAlong(const PlanStep& s, PreparedStep& p) const;
  void prepareMove(std::size_t i, PreparedStep& p, PreparedPlan::Impl::Sets& sets) const;

  PreparedPlan::Impl& m_;
  std::string features_;  // the scene's feature names, for messages
  std::string where_;     // "plan step k"
  std::optional<sim_detail::ImageModel> image_;
};

void StepPreparer::require(Sensing s) const {
  const std::vector<Sensing>& listed = m_.plan.sensing;
  if (std::find(listed.begin(), listed.end(), s) == listed.end())
    throw InputError(where_ + ": uses " + std::string(toString(s)) +
                     " sensing, which the plan's sensing does not list");
}

int StepPreparer::surfaceIndex(const std::string& name) const {
  if (!m_.scene.camera)
    throw InputError(where_ + ": uses surface '" + name + "', but the scene has no camera");
  const std::vector<CSpaceSurface>& surfaces = m_.problem.surfaces;
  const auto it = std::find_if(surfaces.begin(), surfaces.end(),
                               [&](const CSpaceSurface& c) { return c.name == name; });
  if (it == surfaces.end())
    throw InputError(where_ + ": unknown surface '" + name + "'; the scene's features are " +
                     (features_.empty() ? std::string("none") : features_));
  if (!it->in_view) throw InputError(where_ + ": surface '" + name + "' is not in the camera's view");
  return static_cast<int>(it - surfaces.begin());
}

void StepPreparer::prepare(std::size_t i) {
  const PlanStep& s = m_.plan.steps[i];
  PreparedStep p;
  p.number = static_cast<int>(i + 1);
  p.name = "step " + std::to_string(p.number) + " (" + describeAction(s) + ", until " +
           describeTermination(s) + ")";
  where_ = "plan step " + std::to_string(p.number);
  if (s.expected_segments.empty() && s.expected_region.empty())
    throw InputError(where_ + ": no expected set (expected.segments or expected.region)");
  PreparedPlan::Impl::Sets sets;
  sets.expected = s.expected_segments;
  if (!s.expected_region.empty()) sets.expected_region = RingSet(s.expected_region);
  p.motion = m_.problem.motion;
  p.motion.cone_half_angle = m_.errors.cone_half_angle;
  p.motion.velocity = s.velocity;
  p.termination.on = s.stop;
  if (s.action == PlanStep::Action::kVisualCompliant)
    prepareVisionForce(s, p);
  else if (s.action == PlanStep::Action::kAlongSurface)
    prepareAlong(s, p);
  else
    prepareMove(i, p, sets);
  m_.steps.push_back(std::move(p));
  m_.sets.push_back(std::move(sets));
}

void StepPreparer::prepareVisionForce(const PlanStep& s, PreparedStep& p) {
  require(Sensing::kVision);
  require(Sensing::kForce);
  if (s.stop != StopOn::kStick || s.expected_segments.empty())
    throw InputError(where_ + ": goal-driven vision + force ends on stick in expected segments");
  if (!m_.scene.camera) throw InputError(where_ + ": vision + force, but the scene has no camera");
  if (!image_) image_.emplace(m_.scene);
  p.kind = StepKind::kVisionForce;
  p.target = 0.5 * (s.expected_segments.front().a + s.expected_segments.front().b);
  if (std::isnan(image_->image(p.target)))
    throw InputError(where_ + ": the goal " + format(p.target) + " is not in the camera's view");
}

void StepPreparer::prepareAlong(const PlanStep& s, PreparedStep& p) const {
  require(Sensing::kVision);
  require(Sensing::kForce);
  if (s.stop != StopOn::kContact)
    throw InputError(where_ + ": a Type II motion along a surface ends on contact only");
  p.kind = StepKind::kAlong;
  p.feature = surfaceIndex(s.surface);
  p.toward_camera = s.toward_camera;
}

// A guarded move (kMove), by its termination predicate.
void StepPreparer::prepareMove(std::size_t i, PreparedStep& p,
                               PreparedPlan::Impl::Sets& sets) const {
  const PlanStep& s = m_.plan.steps[i];
  p.motion.validate();
  Termination& term = p.termination;
  switch (s.stop) {
    case StopOn::kContact:
    case StopOn::kStick:
      require(Sensing::kForce);
      p.kind = s.stop == StopOn::kStick ? StepKind::kStick : StepKind::kContact;
      term.normal = s.stop_normal;
      term.normal_cone = s.stop_normal_cone;
      term.normal_error = m_.problem.normal_error;
      break;
    case StopOn::kCrossing: {
      require(Sensing::kVision);
      p.kind = StepKind::kCrossing;
      p.feature = surfaceIndex(s.stop_surface);
      p.band = m_.problem.surfaces[static_cast<std::size_t>(p.feature)].band_half_width;
      const std::vector<PlanStep>& steps = m_.plan.steps;
      if (i + 1 < steps.size() && steps[i + 1].action == PlanStep::Action::kMove &&
          !steps[i + 1].preimage.empty())
        sets.next_preimage = RingSet(steps[i + 1].preimage);
      break;
    }
    case StopOn::kRegion:
      require(Sensing::kPosition);
      if (s.stop_region.empty()) throw InputError(where_ + ": the position predicate has no region");
      p.kind = StepKind::kRegion;
      sets.stop_region = RingSet(s.stop_region);
      term.region = s.stop_region;
      break;
    case StopOn::kRelease:
      require(Sensing::kForce);
      if (s.expected_region.empty())
        throw InputError(where_ +
                         ": a release step ends in a region (expected.region: the lift-off "
                         "set widened by the travel)");
      p.kind = StepKind::kRelease;
      break;
  }
}

}  // namespace

PreparedPlan::PreparedPlan(const Scene& scene, const Plan& plan, double inflate) {
  checkPlan(scene, plan);
  auto impl = std::make_unique<Impl>(scene, plan);
  Impl& m = *impl;
  m.errors = inflatedBounds(scene, m.problem, inflate);
  const Box& b = m.problem.cspace.bounds();
  m.diagonal = (b.hi() - b.lo()).norm();
  m.tolerance = 1e-7 * m.diagonal;
  m.goal_segments = m.problem.goal.segments;
  if (m.problem.goal_is_region) m.goal_region = RingSet(m.problem.goal.region);
  StepPreparer preparer(m);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) preparer.prepare(i);
  impl_ = std::move(impl);
}

PreparedPlan::~PreparedPlan() = default;
PreparedPlan::PreparedPlan(PreparedPlan&&) noexcept = default;
PreparedPlan& PreparedPlan::operator=(PreparedPlan&&) noexcept = default;

const Scene& PreparedPlan::scene() const {
  return impl_->scene;
}
const Plan& PreparedPlan::plan() const {
  return impl_->plan;
}
const PlanningProblem& PreparedPlan::problem() const {
  return impl_->problem;
}
const TrialErrorBounds& PreparedPlan::errors() const {
  return impl_->errors;
}
const std::vector<PreparedStep>& PreparedPlan::steps() const {
  return impl_->steps;
}
double PreparedPlan::diagonal() const {
  return impl_->diagonal;
}
double PreparedPlan::tolerance() const {
  return impl_->tolerance;
}
Vec2 PreparedPlan::startCentre() const {
  return impl_->problem.start;
}
double PreparedPlan::startRadius() const {
  return impl_->errors.start_radius;
}

bool PreparedPlan::inTerminalSet(int step, const Vec2& x, double slack) const {
  const Impl& m = *impl_;
  VISCON_CHECK(step >= 0 && step < static_cast<int>(m.steps.size()), "step out of range");
  const PreparedStep& p = m.steps[static_cast<std::size_t>(step)];
  const Impl::Sets& s = m.sets[static_cast<std::size_t>(step)];
  const double tol = m.tolerance + slack;
  switch (p.kind) {
    case StepKind::kCrossing: {
      const double w = 2.0 * p.band + tol;
      for (const Segment& e : s.expected)
        if (inRectangle(x, e, w)) return true;
      return !s.next_preimage.empty() && s.next_preimage.containsWithin(x, tol);
    }
    case StepKind::kRegion:
      // Q = P ⊖ ε fires somewhere in Q ⊕ ε ⊆ P (DESIGN §6, subgoals).
      return s.expected_region.containsWithin(x, tol) ||
             s.stop_region.containsWithin(x, m.problem.position_sensing + tol);
    default:
      return distanceToSegments(x, s.expected) <= tol || s.expected_region.containsWithin(x, tol);
  }
}

double PreparedPlan::distanceToTerminalSet(int step, const Vec2& x) const {
  const Impl& m = *impl_;
  VISCON_CHECK(step >= 0 && step < static_cast<int>(m.steps.size()), "step out of range");
  const Impl::Sets& s = m.sets[static_cast<std::size_t>(step)];
  double d = distanceToSegments(x, s.expected);
  if (!s.expected_region.empty())
    d = std::min(d, s.expected_region.locate(x) != Containment::kOutside
                        ? 0.0
                        : s.expected_region.distance(x));
  return d;
}

bool PreparedPlan::inGoal(const Vec2& x, double slack) const {
  const Impl& m = *impl_;
  const double tol = m.tolerance + slack;
  return m.problem.goal_is_region ? m.goal_region.containsWithin(x, tol)
                                  : distanceToSegments(x, m.goal_segments) <= tol;
}

}  // namespace viscon
