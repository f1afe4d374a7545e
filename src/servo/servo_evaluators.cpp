// A servo task's runs and its own check: convergence from many starts (vision + force), the
// localised crossing against the exact one (guarded stop), and the true image error along
// the run against the 1.5 px tracking band (Type I, Type II), with the drift without
// correction beside it when asked.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "servo_run.h"
#include "viscon/common/check.h"

namespace viscon::servo_detail {

// Vision + force (paper §5) from task.starts random starts on the table around Ĝ, with
// nominal velocities in random directions (some pointing away from the goal).
ServoReport TaskRun::evaluateVisionForce() {
  // The degenerate case first: a plane through the camera centre, seen edge-on.
  const double view_sine = std::abs(su_.plane.signedDistance(cam_.centre())) /
                           (task_.cell.goalMark() - cam_.centre()).norm();
  if (view_sine < std::sin(VisionForceOptions{}.min_view_angle))
    return finish(failed(report_, ServoOutcome::kDegenerate,
                         "the table plane passes (nearly) through the camera centre (view angle " +
                             format(std::asin(view_sine) * 180 / std::numbers::pi) +
                             "°): image distance does not fix the position on it"));
  double residual = 0;
  const auto q_goal =
      solvePoint(su_.arm, task_.point_in_tool, su_.goal_true, task_.start.seed_joints, &residual);
  if (!q_goal)
    return finish(failed(report_, ServoOutcome::kUnreachable,
                         "the goal " + format(su_.goal_true) + " is out of the arm's reach"));
  std::mt19937_64 rng(task_.start_seed);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi);
  std::uniform_real_distribution<double> radius(task_.start_radius_min, task_.start_radius_max);
  report_.starts = task_.starts;
  // Ĝ' is observed once, with the arm at its seed pose: at a start near the goal the tool
  // may hide part of the goal mark and bias its centroid.
  if (!su_.arm.limits().contains(task_.start.seed_joints))
    return finish(failed(report_, ServoOutcome::kUnreachable,
                         "start.seed_joints are outside the joint limits"));
  const Observation goal_view = observe(task_.start.seed_joints, true);
  if (!goal_view.ok) return finish(failed(report_, ServoOutcome::kNoImage, goal_view.why));
  std::string first_failure;
  for (int n = 0; n < task_.starts; ++n) {
    const double a = angle(rng), rr = radius(rng), b = angle(rng);
    if (!runVisionForceStart(n, *q_goal, a, rr, b, goal_view, first_failure))
      return finish(report_);
  }
  // One value per start (the final image distance): max and RMS over the starts.
  report_.image_px.rms = std::sqrt(report_.image_px.rms / task_.starts);
  report_.outcome =
      report_.converged == report_.starts ? ServoOutcome::kSuccess : ServoOutcome::kFailed;
  report_.message = report_.outcome == ServoOutcome::kSuccess
                        ? "converged from every start"
                        : std::to_string(report_.starts - report_.converged) +
                              " start(s) failed; first: " + first_failure;
  return finish(report_);
}

// Start n: P̂ at `radius` from Ĝ in direction `angle` on the table (unless the task gives
// its single start), nominal velocity in direction `heading`. False: the task ends here
// (report_ says why).
bool TaskRun::runVisionForceStart(int n, const JointVector& q_goal, double angle, double radius,
                                  double heading, const Observation& goal_view,
                                  std::string& first_failure) {
  JointVector q0 = su_.q0;
  if (task_.starts > 1 || !(task_.start.point || task_.start.joints)) {
    double residual = 0;
    const Vec3 start = su_.goal_true + radius * Vec3(std::cos(angle), std::sin(angle), 0);
    const auto q = solvePoint(su_.arm, task_.point_in_tool, start, q_goal, &residual);
    if (!q) {
      report_ = failed(report_, ServoOutcome::kUnreachable,
                       "start " + std::to_string(n) + " " + format(start) + " is out of reach");
      return false;
    }
    q0 = *q;
  }
  const Observation ob = observe(q0, false);
  if (!ob.ok) {
    report_ = failed(report_, ServoOutcome::kNoImage, ob.why);
    return false;
  }
  const Vec3 nominal = task_.nominal_speed * Vec3(std::cos(heading), std::sin(heading), 0);
  KinematicsWorkspace ws(su_.arm);
  if (nominal.dot(su_.goal_true - su_.arm.pointPosition(q0, task_.point_in_tool, ws)) < 0)
    ++report_.away;
  const std::unique_ptr<VisionForceLaw> law =
      makeVisionForceLaw(task_, su_, n, nominal, goal_view.goal);
  if (law->viewSine(q0) < std::sin(VisionForceOptions{}.min_view_angle)) {
    report_ = failed(report_, ServoOutcome::kDegenerate,
                     "the table plane passes (nearly) through the camera centre: image "
                     "distance does not fix the position on it");
    return false;
  }
  const SimulationResult r = runLaw(*law, q0, n == 0, su_.plane, ob, goal_view.goal);
  account(r);
  ServoReport tmp;
  const bool done = statusOutcome(r, tmp);
  const double miss = (r.point - su_.goal_true).norm();
  report_.worst_miss_mm = std::max(report_.worst_miss_mm, 1e3 * miss);
  if (!r.trace.empty()) report_.final_force = r.trace.back().normal_force;
  const auto uv = cam_.projectToPixel(r.point);
  const double img = uv ? (*uv - goal_view.goal).norm() : 0.0;
  report_.image_px.max = std::max(report_.image_px.max, img);
  report_.image_px.rms += img * img;
  report_.image_px.final = img;
  report_.travel = std::max(report_.travel, pathLength(r));
  if (n == 0) report_.status = r.status;
  if (done && miss < task_.tolerance) {
    ++report_.converged;
  } else if (first_failure.empty()) {
    first_failure = "start " + std::to_string(n) + ": " +
                    (done ? "missed the goal by " + format(1e3 * miss) + " mm" : tmp.message);
    if (!done && report_.converged == 0 && task_.starts == 1) {
      report_.outcome = tmp.outcome;
      report_.message = tmp.message;
      return false;
    }
  }
  return true;
}

// Type I, Type II and the guarded stop: one run with the correction on (frames written),
// and for tracking laws one more without it when the task compares them.
ServoReport TaskRun::evaluateImageLaw() {
  const Observation ob = observe(su_.q0, false);
  if (!ob.ok) return finish(failed(report_, ServoOutcome::kNoImage, ob.why));
  const VisualSurface observed = observedSurface(ob);
  const std::optional<Vec2> target = typeTwoTarget(task_, su_.model.camera, observed, ob);
  std::unique_ptr<ServoLaw> law = makeImageLaw(task_, su_.model, observed, ob, task_.gain);
  const SimulationResult r = runLaw(*law, su_.q0, true, std::nullopt, ob, target);
  account(r);
  report_.travel = pathLength(r);
  const bool done = statusOutcome(r, report_);
  if (task_.law == ServoLawKind::kGuardedStop) {
    if (!done) return finish(report_);
    return finish(evaluateGuardedStop(static_cast<const VisualGuardedStop&>(*law), r));
  }
  report_.image_px = trackingErrors(r, target);
  if (task_.compare_without_correction) {
    std::unique_ptr<ServoLaw> open = makeImageLaw(task_, su_.model, observed, ob, 0.0);
    const SimulationResult r0 = runLaw(*open, su_.q0, false, std::nullopt, ob, target);
    account(r0);
    report_.drift_px = trackingErrors(r0, target);
  }
  if (!done) return finish(report_);
  const bool tracked = report_.image_px.max < 1.5;
  report_.outcome = tracked ? ServoOutcome::kSuccess : ServoOutcome::kFailed;
  report_.message = tracked ? "P̂'s image stayed within 1.5 px of its target"
                            : "P̂'s image left the 1.5 px tracking band";
  return finish(report_);
}

// The guarded stop's true stop against the true path's exact crossing of the true surface:
// a success within the sensing band, one pixel at the crossing's depth (DESIGN §3).
ServoReport TaskRun::evaluateGuardedStop(const VisualGuardedStop& guard,
                                         const SimulationResult& r) {
  if (!guard.crossing()) return failed(report_, ServoOutcome::kFailed, "no crossing was localised");
  const VisualSurface& truth = *su_.truth;
  const double pw = cam_.sensor().pixel_width;
  KinematicsWorkspace ws(su_.arm);
  const Vec3 stop = su_.arm.pointPosition(guard.crossing()->q, task_.point_in_tool, ws);
  std::optional<Vec3> exact;
  for (std::size_t i = 0; i + 1 < r.trace.size() && !exact; ++i) {
    const auto hits = truth.intersectSegment(r.trace[i].point, r.trace[i + 1].point);
    if (!hits.empty()) exact = hits.front().point;
  }
  const Projection sp = cam_.project(stop);
  report_.image_px.final =
      sp.ok() ? truth.imageDistance(Vec2(sp.image.xi, sp.image.xj)).distance / pw : 0;
  report_.image_px.max = report_.image_px.rms = report_.image_px.final;
  if (!exact) return failed(report_, ServoOutcome::kFailed, "the true path never crossed the surface");
  report_.stop_error_mm = 1e3 * (stop - *exact).norm();
  const double band = pw * cam_.depth(*exact) / cam_.focalLength();
  report_.outcome =
      report_.stop_error_mm < 1e3 * band ? ServoOutcome::kSuccess : ServoOutcome::kFailed;
  char text[160];
  std::snprintf(text, sizeof text, "stopped %.3f mm from the exact crossing (1 px band: %.3f mm)",
                report_.stop_error_mm, 1e3 * band);
  report_.message = text;
  return report_;
}

// The true image error of every tick, pixels: from Type II's target, else from the true
// edge's image line.
ErrorStats TaskRun::trackingErrors(const SimulationResult& r,
                                   const std::optional<Vec2>& target) const {
  const double pw = cam_.sensor().pixel_width;
  std::vector<double> e;
  e.reserve(r.trace.size());
  for (const TraceSample& s : r.trace) {
    if (!s.image.ok()) {
      e.push_back(0.0);
      continue;
    }
    const Vec2 xy(s.image.image.xi, s.image.image.xj);
    e.push_back(target ? (cam_.toPixel(xy) - *target).norm()
                       : su_.truth->imageDistance(xy).distance / pw);
  }
  return statsOf(e);
}

}  // namespace viscon::servo_detail
