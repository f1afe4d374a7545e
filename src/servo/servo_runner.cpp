// The servo task runner: set-up from the task, observation of the first frame, the law, the
// run(s) in the chosen world and the report.
#include "viscon/servo/servo_task.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/control/type_one_law.h"
#include "viscon/control/type_two_law.h"
#include "viscon/control/vision_force_law.h"
#include "viscon/control/visual_guarded_stop.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/robot/puma560.h"
#include "viscon/servo/physics_servo_simulation.h"
#include "viscon/surfaces/segment_feature.h"
#include "viscon/vision/edge_extractor.h"

namespace viscon {

namespace {

using Clock = std::chrono::steady_clock;

// Joints that put the true P̂ at `target`, by damped Newton steps from `seed`; nothing when
// the residual stays above 1e-6 m (out of reach) or the result leaves the joint limits.
std::optional<JointVector> solvePoint(const DhChain& arm, const Vec3& point_in_tool,
                                      const Vec3& target, JointVector q, double* residual) {
  KinematicsWorkspace ws(arm);
  DlsOptions o;
  const DampedLeastSquares dls(o);
  double err = 0;
  for (int it = 0; it < 200; ++it) {
    const PointKinematics k = arm.pointKinematics(q, point_in_tool, ws);
    Vec3 e = target - k.point;
    err = e.norm();
    if (err < 1e-10) break;
    if (err > 0.05) e *= 0.05 / err;  // small steps keep Newton in one branch
    q += dls.solve(Mat36(k.jacobian.topRows<3>()), e).qdot;
  }
  err = (arm.pointPosition(q, point_in_tool, ws) - target).norm();
  if (residual) *residual = err;
  if (!(err < 1e-6) || !arm.limits().contains(q)) return std::nullopt;
  return q;
}

Vec3 pixelToWorld(const Camera& camera, const Vec2& uv, double depth) {
  return camera.unprojectAtDepth(camera.fromPixel(uv), depth);
}

// The image measurements the controller's set-up needs, observed before the motion.
struct Observation {
  bool ok = true;
  std::string why;
  Vec2 marker = Vec2::Zero();  // P̂'s image at the start
  Vec2 edge_from = Vec2::Zero(), edge_to = Vec2::Zero();
  std::vector<Vec2> edge_points;
  Vec2 goal = Vec2::Zero();
};

Observation missing(std::string why) {
  Observation ob;
  ob.ok = false;
  ob.why = std::move(why);
  return ob;
}

struct Setup {
  DhChain arm = puma560::model();
  JointVector q0 = JointVector::Zero();
  std::optional<physics::CellEdge> edge;
  std::optional<VisualSurface> truth;  // the true edge's surface (oracle)
  ContactPlane plane;                  // the plane P̂ moves in on the table
  Vec3 goal_true = Vec3::Zero();       // Ĝ: true ray through the goal mark ∩ plane
};

}  // namespace

namespace detail {
ServoReport runTask(const ServoTask& task, const ServoRunOptions& options, Clock::time_point start);
}

ServoReport runServoTask(const ServoTask& task, const ServoRunOptions& options) {
  return detail::runTask(task, options, Clock::now());
}

namespace detail {

namespace {

ServoReport fail(ServoReport r, ServoOutcome outcome, std::string message) {
  r.outcome = outcome;
  r.message = std::move(message);
  return r;
}

physics::PumaWorldOptions worldOptions(const ServoTask& task) {
  physics::PumaWorldOptions w;
  w.cell = task.cell;
  w.point_in_tool = task.point_in_tool;
  w.marker_radius = task.marker_radius;
  w.width = task.camera.sensor().pixels_u;
  w.height = task.camera.sensor().pixels_v;
  return w;
}

PhysicsServoOptions physicsOptions(const ServoTask& task) {
  PhysicsServoOptions o;
  o.servo_rate = task.servo_rate;
  o.camera_rate = task.camera_rate;
  o.latency_frames = task.latency_frames;
  o.duration = task.duration;
  o.world = worldOptions(task);
  return o;
}

SimulationOptions kinematicOptions(const ServoTask& task) {
  SimulationOptions o;
  o.servo_rate = task.servo_rate;
  o.camera_rate = task.camera_rate;
  o.latency_frames = task.latency_frames;
  o.duration = task.duration;
  o.noise_px = task.noise_px;
  o.quantisation_px = task.quantisation_px;
  return o;
}

ErrorStats statsOf(const std::vector<double>& v) {
  ErrorStats s;
  for (double x : v) {
    s.max = std::max(s.max, x);
    s.rms += x * x;
  }
  if (!v.empty()) {
    s.rms = std::sqrt(s.rms / static_cast<double>(v.size()));
    s.final = v.back();
  }
  return s;
}

double pathLength(const SimulationResult& r) {
  double l = 0;
  for (std::size_t i = 1; i < r.trace.size(); ++i)
    l += (r.trace[i].point - r.trace[i - 1].point).norm();
  return l;
}

}  // namespace

ServoReport runTask(const ServoTask& task, const ServoRunOptions& options,
                    Clock::time_point t_start) {
  task.validate();
  ServoReport report;
  report.task = task.name;
  report.law = task.law;
  report.world = options.world;
  const Camera& cam = task.camera;
  const double pw = cam.sensor().pixel_width;
  Setup su;
  const PerturbedModel model = task.model_seed == 0
                                   ? PerturbedModel{su.arm, cam}
                                   : perturbedModel(su.arm, cam, task.model_error, task.model_seed);
  const Camera& model_cam = model.camera;
  CorrectionOptions co;
  co.gain = task.gain;

  // The feature and the true start.
  Vec3 start_point = Vec3::Zero();
  bool have_point = false;
  if (task.law != ServoLawKind::kVisionForce) {
    su.edge = task.cell.edge(task.feature);
    for (const Vec3& x : {su.edge->from, su.edge->to})
      if (!cam.inFieldOfView(x))
        return fail(report, ServoOutcome::kNoImage,
                    "feature '" + task.feature + "' end " + format(x) + " is " +
                        (cam.depth(x) > 0 ? "out of the camera's view" : "behind the camera"));
    su.truth.emplace(cam, SegmentFeature(su.edge->from, su.edge->to));
    if (task.start.on_surface) {
      const Vec3 x = su.truth->featurePoint(task.start.tau);
      start_point = x + task.start.standoff * (cam.centre() - x).normalized() + task.start.shift;
      have_point = true;
    }
  }
  if (task.start.point) start_point = *task.start.point, have_point = true;
  su.plane = ContactPlane{Vec3::UnitZ(), task.cell.table_top + task.marker_radius};
  {
    // Ĝ: where the image goal Ĝ' (the goal mark's image) meets P̂'s plane on the table.
    const Vec3 m = task.cell.goalMark(), c = cam.centre();
    const double denom = m.z() - c.z();
    if (std::abs(denom) > 1e-12) su.goal_true = c + (su.plane.offset - c.z()) / denom * (m - c);
  }
  if (task.start.joints) {
    su.q0 = *task.start.joints;
    if (!su.arm.limits().contains(su.q0))
      return fail(report, ServoOutcome::kUnreachable,
                  "start.joints: joint " +
                      std::to_string(su.arm.limits().firstViolation(su.q0) + 1) +
                      " is outside its limits");
  } else if (have_point) {
    double residual = 0;
    const auto q =
        solvePoint(su.arm, task.point_in_tool, start_point, task.start.seed_joints, &residual);
    if (!q)
      return fail(report, ServoOutcome::kUnreachable,
                  "the start point " + format(start_point) + " is out of the arm's reach " +
                      "or joint limits (closest " + format(1e3 * residual) + " mm away)");
    su.q0 = *q;
  } else if (task.law == ServoLawKind::kVisionForce) {
    su.q0 = task.start.seed_joints;
  } else {
    throw InputError("task start: expected joints, point or on_surface");
  }
  {
    KinematicsWorkspace ws(su.arm), wm(model.arm);
    report.model_error_mm = 1e3 * (su.arm.pointPosition(su.q0, task.point_in_tool, ws) -
                                   model.arm.pointPosition(su.q0, task.point_in_tool, wm))
                                      .norm();
  }

  // The world.
  std::unique_ptr<PhysicsServoSimulation> psim;
  if (options.world == ServoWorld::kPhysics) {
    std::string why;
    if (!physics::offscreenAvailable(&why))
      throw InputError("the physics world needs offscreen rendering: " + why +
                       " (use --world kinematic)");
    psim = std::make_unique<PhysicsServoSimulation>(su.arm, cam, physicsOptions(task));
  }

  // Observe the start: P̂'s marker, the feature's image line, the goal mark.
  auto observe = [&](const JointVector& q, bool want_goal) {
    Observation ob;
    KinematicsWorkspace ws(su.arm);
    const Vec3 p = su.arm.pointPosition(q, task.point_in_tool, ws);
    if (!psim) {
      const auto uv = cam.projectToPixel(p);
      if (!uv || !cam.inFieldOfView(p))
        return missing("P̂ is not in the camera's view at the start");
      ob.marker = *uv;
      if (su.edge)
        ob.edge_from = *cam.projectToPixel(su.edge->from),
        ob.edge_to = *cam.projectToPixel(su.edge->to);
      const auto g = cam.projectToPixel(task.cell.goalMark());
      if (g) ob.goal = *g;
      return ob;
    }
    const physics::Frame& f = psim->look(q);
    const vision::ImageView view{f.width, f.height, f.rgb.data()};
    const vision::MarkerResult m = vision::extractMarker(view);
    if (!m.ok())
      return missing(std::string("P̂'s marker is not visible at the start (") +
                     std::string(vision::toString(m.status)) + ")");
    ob.marker = m.centroid;
    if (su.edge) {
      // Predicted by the controller's model of the camera and the nominal cell.
      const auto a = model_cam.projectToPixel(su.edge->from),
                 b = model_cam.projectToPixel(su.edge->to);
      if (!a || !b) return missing("the feature is behind the controller's camera");
      vision::EdgeOptions eo;
      eo.exclude.push_back(
          {m.centroid, 4.0 * std::sqrt(std::max(m.area, 1.0) / std::numbers::pi) + 4});
      const vision::EdgeResult e = vision::extractEdge(view, *a, *b, eo);
      if (!e.ok())
        return missing("feature '" + task.feature + "' not found in the image (" +
                       std::string(vision::toString(e.status)) + ")");
      ob.edge_from = e.from, ob.edge_to = e.to, ob.edge_points = e.samples;
      const auto ta = cam.projectToPixel(su.edge->from), tb = cam.projectToPixel(su.edge->to);
      report.edge_error_px = std::max(
          report.edge_error_px, std::max(std::abs(e.distance(*ta)), std::abs(e.distance(*tb))));
    }
    if (want_goal) {
      vision::MarkerOptions go;
      go.colour = vision::MarkColour::kGreen;
      const vision::MarkerResult g = vision::extractMarker(view, go);
      if (!g.ok()) return missing("the goal mark is not visible");
      ob.goal = g.centroid;
    }
    return ob;
  };

  // The observed feature as a surface of the controller's camera: its image curve is the
  // observed line; its points are that line back-projected at the model's depth of the edge.
  auto observedSurface = [&](const Observation& ob) {
    const double d0 = model_cam.depth(su.edge->from), d1 = model_cam.depth(su.edge->to);
    return VisualSurface(model_cam, SegmentFeature(pixelToWorld(model_cam, ob.edge_from, d0),
                                                   pixelToWorld(model_cam, ob.edge_to, d1)));
  };

  // One run of a law, in the chosen world.
  auto runLaw = [&](ServoLaw& law, const JointVector& q0, bool write_frames,
                    const std::optional<ContactPlane>& table, const Observation& ob,
                    std::optional<Vec2> target) {
    if (!psim) {
      SimulationOptions so = kinematicOptions(task);
      so.table = table;
      const ServoSimulation sim(su.arm, cam, task.point_in_tool, so);
      return sim.run(law, q0);
    }
    PhysicsServoOptions po = physicsOptions(task);
    if (write_frames && options.on_frame) {
      po.on_frame = [&](const RenderedFrame& rf) {
        ServoFrameOut out;
        out.index = rf.index;
        out.width = rf.frame->width;
        out.height = rf.frame->height;
        out.rgb = rf.frame->rgb.data();
        if (rf.marker.ok()) out.marker = rf.marker.centroid;
        if (su.edge) out.edges.push_back({ob.edge_from, ob.edge_to});
        out.edge_points = ob.edge_points;
        out.target = target;
        char buf[128];
        std::snprintf(buf, sizeof buf, "%s  t = %.3f s  frame %ld", task.name.c_str(), rf.time,
                      rf.index);
        out.caption = buf;
        options.on_frame(out);
      };
    }
    psim = std::make_unique<PhysicsServoSimulation>(su.arm, cam, po);
    SimulationResult r = psim->run(law, q0);
    const VisionRunStats& vs = psim->visionStats();
    report.extraction_max_px = std::max(report.extraction_max_px, vs.extraction_max_px);
    report.extraction_rms_px = std::max(report.extraction_rms_px, vs.extraction_rms_px);
    if (vs.rendered > 0) {
      report.render_ms = 1e3 * vs.render_seconds / static_cast<double>(vs.rendered);
      report.extract_ms = 1e3 * vs.extract_seconds / static_cast<double>(vs.rendered);
    }
    return r;
  };

  auto statusOutcome = [&](const SimulationResult& r, ServoReport& rep) {
    rep.status = r.status;
    switch (r.status) {
      case SimulationStatus::kLawDone:
        return true;
      case SimulationStatus::kNoImage:
        rep.outcome = ServoOutcome::kNoImage;
        rep.message = "the image of P̂ was lost (out of view, occluded, or behind the camera)";
        return false;
      case SimulationStatus::kDegenerate:
        rep.outcome = ServoOutcome::kDegenerate;
        rep.message =
            "the plane passes (nearly) through the camera centre: image distance "
            "does not fix the position on it";
        return false;
      case SimulationStatus::kJointLimit:
        rep.outcome = ServoOutcome::kUnreachable;
        rep.message = "joint " + std::to_string(r.joint + 1) + " reached its limit";
        return false;
      case SimulationStatus::kTimeLimit:
        rep.outcome = ServoOutcome::kTimeLimit;
        rep.message = "the motion did not finish within servo.duration";
        return false;
    }
    return false;
  };

  auto account = [&](const SimulationResult& r) {
    report.max_damping = std::max(report.max_damping, r.max_damping);
    report.frames += r.frames;
    report.sim_time += r.time;
  };
  auto finish = [&](ServoReport r) {
    r.wall_seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
    return r;
  };

  if (task.law == ServoLawKind::kVisionForce) {
    // The degenerate case first (paper §5): a plane through the camera centre, seen edge-on.
    const double view_sine = std::abs(su.plane.signedDistance(cam.centre())) /
                             (task.cell.goalMark() - cam.centre()).norm();
    if (view_sine < std::sin(VisionForceOptions{}.min_view_angle))
      return finish(fail(report, ServoOutcome::kDegenerate,
                         "the table plane passes (nearly) through the camera centre (view angle " +
                             format(std::asin(view_sine) * 180 / std::numbers::pi) +
                             "°): image distance does not fix the position on it"));
    // Random starts on the table around Ĝ (on P̂'s plane), nominal velocities in random
    // directions (some pointing away from the goal).
    double residual = 0;
    const auto q_goal =
        solvePoint(su.arm, task.point_in_tool, su.goal_true, task.start.seed_joints, &residual);
    if (!q_goal)
      return finish(fail(report, ServoOutcome::kUnreachable,
                         "the goal " + format(su.goal_true) + " is out of the arm's reach"));
    std::mt19937_64 rng(task.start_seed);
    std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi);
    std::uniform_real_distribution<double> radius(task.start_radius_min, task.start_radius_max);
    report.starts = task.starts;
    // Ĝ' is observed once, with the arm at its seed pose: at a start near the goal the tool
    // may hide part of the goal mark and bias its centroid.
    if (!su.arm.limits().contains(task.start.seed_joints))
      return finish(fail(report, ServoOutcome::kUnreachable,
                         "start.seed_joints are outside the joint limits"));
    const Observation goal_view = observe(task.start.seed_joints, true);
    if (!goal_view.ok) return finish(fail(report, ServoOutcome::kNoImage, goal_view.why));
    std::string first_failure;
    for (int n = 0; n < task.starts; ++n) {
      const double a = angle(rng), rr = radius(rng), b = angle(rng);
      JointVector q0 = su.q0;
      if (task.starts > 1 || !(task.start.point || task.start.joints)) {
        const Vec3 start = su.goal_true + rr * Vec3(std::cos(a), std::sin(a), 0);
        const auto q = solvePoint(su.arm, task.point_in_tool, start, *q_goal, &residual);
        if (!q)
          return finish(
              fail(report, ServoOutcome::kUnreachable,
                   "start " + std::to_string(n) + " " + format(start) + " is out of reach"));
        q0 = *q;
      }
      const Observation ob = observe(q0, false);
      if (!ob.ok) return finish(fail(report, ServoOutcome::kNoImage, ob.why));
      VisionForceOptions vo;
      vo.nominal = task.nominal_speed * Vec3(std::cos(b), std::sin(b), 0);
      vo.desired_force = task.desired_force;
      vo.converged_px = task.converged_px;
      KinematicsWorkspace ws(su.arm);
      if (vo.nominal.dot(su.goal_true - su.arm.pointPosition(q0, task.point_in_tool, ws)) < 0)
        ++report.away;
      const std::uint64_t seed =
          task.model_seed == 0 ? 0 : task.model_seed + static_cast<std::uint64_t>(n % 10);
      const PerturbedModel m = seed == 0 ? PerturbedModel{su.arm, cam}
                                         : perturbedModel(su.arm, cam, task.model_error, seed);
      VisionForceLaw law(CorrectionStep(m.arm, m.camera, task.point_in_tool, co), su.plane,
                         goal_view.goal, vo);
      if (law.viewSine(q0) < std::sin(vo.min_view_angle))
        return finish(fail(report, ServoOutcome::kDegenerate,
                           "the table plane passes (nearly) through the camera centre: image "
                           "distance does not fix the position on it"));
      const SimulationResult r = runLaw(law, q0, n == 0, su.plane, ob, goal_view.goal);
      account(r);
      ServoReport tmp;
      const bool done = statusOutcome(r, tmp);
      const double miss = (r.point - su.goal_true).norm();
      report.worst_miss_mm = std::max(report.worst_miss_mm, 1e3 * miss);
      if (!r.trace.empty()) report.final_force = r.trace.back().normal_force;
      const auto uv = cam.projectToPixel(r.point);
      const double img = uv ? (*uv - goal_view.goal).norm() : 0.0;
      report.image_px.max = std::max(report.image_px.max, img);
      report.image_px.rms += img * img;
      report.image_px.final = img;
      report.travel = std::max(report.travel, pathLength(r));
      if (n == 0) report.status = r.status;
      if (done && miss < task.tolerance) {
        ++report.converged;
      } else if (first_failure.empty()) {
        first_failure = "start " + std::to_string(n) + ": " +
                        (done ? "missed the goal by " + format(1e3 * miss) + " mm" : tmp.message);
        if (!done && report.converged == 0 && task.starts == 1) {
          report.outcome = tmp.outcome;
          report.message = tmp.message;
          return finish(report);
        }
      }
    }
    // One value per start (the final image distance): max and RMS over the starts.
    report.image_px.rms = std::sqrt(report.image_px.rms / task.starts);
    report.outcome =
        report.converged == report.starts ? ServoOutcome::kSuccess : ServoOutcome::kFailed;
    report.message = report.outcome == ServoOutcome::kSuccess
                         ? "converged from every start"
                         : std::to_string(report.starts - report.converged) +
                               " start(s) failed; first: " + first_failure;
    return finish(report);
  }

  const Observation ob = observe(su.q0, false);
  if (!ob.ok) return finish(fail(report, ServoOutcome::kNoImage, ob.why));
  const VisualSurface observed = observedSurface(ob);
  const VisualSurface& truth = *su.truth;

  auto makeLaw = [&](double gain) -> std::unique_ptr<ServoLaw> {
    CorrectionOptions c = co;
    c.gain = gain;
    CorrectionStep step(model.arm, model_cam, task.point_in_tool, c);
    switch (task.law) {
      case ServoLawKind::kTypeOne: {
        TypeOneOptions o;
        o.speed = task.speed;
        o.tau_end = task.tau_end;
        return std::make_unique<TypeOneLaw>(std::move(step), observed, task.start.tau, o);
      }
      case ServoLawKind::kTypeTwo: {
        TypeTwoOptions o;
        o.speed = task.speed;
        o.travel = task.travel;
        const double tau1 = observed.imageDistance(model_cam.fromPixel(ob.marker)).tau;
        return std::make_unique<TypeTwoLaw>(std::move(step), observed, tau1, o);
      }
      case ServoLawKind::kGuardedStop:
        return std::make_unique<VisualGuardedStop>(std::move(step), observed, task.velocity);
      case ServoLawKind::kVisionForce:
        break;
    }
    return nullptr;
  };

  // The target of Type II: the start image projected onto the observed line.
  std::optional<Vec2> target;
  if (task.law == ServoLawKind::kTypeTwo) {
    const double tau1 = observed.imageDistance(model_cam.fromPixel(ob.marker)).tau;
    const ImageCoords x = observed.image(tau1);
    target = model_cam.toPixel(Vec2(x.xi, x.xj));
  }
  // The true image error of one tick, pixels.
  auto tickError = [&](const TraceSample& s) {
    if (!s.image.ok()) return 0.0;
    const Vec2 xy(s.image.image.xi, s.image.image.xj);
    if (target) return (cam.toPixel(xy) - *target).norm();
    return truth.imageDistance(xy).distance / pw;
  };
  auto errors = [&](const SimulationResult& r) {
    std::vector<double> e;
    e.reserve(r.trace.size());
    for (const TraceSample& s : r.trace) e.push_back(tickError(s));
    return statsOf(e);
  };

  std::unique_ptr<ServoLaw> law = makeLaw(task.gain);
  const SimulationResult r = runLaw(*law, su.q0, true, std::nullopt, ob, target);
  account(r);
  report.travel = pathLength(r);
  const bool done = statusOutcome(r, report);

  if (task.law == ServoLawKind::kGuardedStop) {
    const auto* guard = static_cast<const VisualGuardedStop*>(law.get());
    if (!done) return finish(report);
    if (!guard->crossing())
      return finish(fail(report, ServoOutcome::kFailed, "no crossing was localised"));
    KinematicsWorkspace ws(su.arm);
    const Vec3 stop = su.arm.pointPosition(guard->crossing()->q, task.point_in_tool, ws);
    std::optional<Vec3> exact;
    for (std::size_t i = 0; i + 1 < r.trace.size() && !exact; ++i) {
      const auto hits = truth.intersectSegment(r.trace[i].point, r.trace[i + 1].point);
      if (!hits.empty()) exact = hits.front().point;
    }
    const Projection sp = cam.project(stop);
    report.image_px.final =
        sp.ok() ? truth.imageDistance(Vec2(sp.image.xi, sp.image.xj)).distance / pw : 0;
    report.image_px.max = report.image_px.rms = report.image_px.final;
    if (!exact)
      return finish(fail(report, ServoOutcome::kFailed, "the true path never crossed the surface"));
    report.stop_error_mm = 1e3 * (stop - *exact).norm();
    // The sensing band (DESIGN §3): one pixel at the crossing's depth.
    const double band = pw * cam.depth(*exact) / cam.focalLength();
    report.outcome =
        report.stop_error_mm < 1e3 * band ? ServoOutcome::kSuccess : ServoOutcome::kFailed;
    char text[160];
    std::snprintf(text, sizeof text, "stopped %.3f mm from the exact crossing (1 px band: %.3f mm)",
                  report.stop_error_mm, 1e3 * band);
    report.message = text;
    return finish(report);
  }

  report.image_px = errors(r);
  if (task.compare_without_correction) {
    std::unique_ptr<ServoLaw> open = makeLaw(0.0);
    const SimulationResult r0 = runLaw(*open, su.q0, false, std::nullopt, ob, target);
    account(r0);
    report.drift_px = errors(r0);
  }
  if (!done) return finish(report);
  const bool tracked = report.image_px.max < 1.5;
  report.outcome = tracked ? ServoOutcome::kSuccess : ServoOutcome::kFailed;
  report.message = tracked ? "P̂'s image stayed within 1.5 px of its target"
                           : "P̂'s image left the 1.5 px tracking band";
  return finish(report);
}

}  // namespace detail

}  // namespace viscon
