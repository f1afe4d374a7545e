// The servo task runner (runServoTask): set-up, observation, the law, its run(s) in the
// chosen world and the task's check (servo_run.h says which file holds which part). Here:
// one run of a law in the kinematic or physics world, and the report's running figures.
#include <cstdio>

#include "servo_run.h"

namespace viscon {

ServoReport runServoTask(const ServoTask& task, const ServoRunOptions& options) {
  const servo_detail::Clock::time_point start = servo_detail::Clock::now();
  task.validate();
  return servo_detail::TaskRun(task, options, start).run();
}

namespace servo_detail {

namespace {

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

}  // namespace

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

bool statusOutcome(const SimulationResult& r, ServoReport& rep) {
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
}

TaskRun::TaskRun(const ServoTask& task, const ServoRunOptions& options, Clock::time_point start)
    : task_(task), options_(options), start_(start), cam_(task.camera), su_(task) {
  report_.task = task.name;
  report_.law = task.law;
  report_.world = options.world;
}

ServoReport TaskRun::run() {
  if (!setUp()) return report_;
  return task_.law == ServoLawKind::kVisionForce ? evaluateVisionForce() : evaluateImageLaw();
}

// One run of `law` from q0 in the chosen world; `write_frames`: hand the rendered frames to
// options.on_frame with the observation and the target drawn.
SimulationResult TaskRun::runLaw(ServoLaw& law, const JointVector& q0, bool write_frames,
                                 const std::optional<ContactPlane>& table, const Observation& ob,
                                 std::optional<Vec2> target) {
  if (!psim_) {
    SimulationOptions so = kinematicOptions(task_);
    so.table = table;
    const ServoSimulation sim(su_.arm, cam_, task_.point_in_tool, so);
    return sim.run(law, q0);
  }
  PhysicsServoOptions po = physicsServoOptions(task_);
  if (write_frames && options_.on_frame) po.on_frame = frameWriter(ob, target);
  psim_ = std::make_unique<PhysicsServoSimulation>(su_.arm, cam_, po);
  SimulationResult r = psim_->run(law, q0);
  const VisionRunStats& vs = psim_->visionStats();
  report_.extraction_max_px = std::max(report_.extraction_max_px, vs.extraction_max_px);
  report_.extraction_rms_px = std::max(report_.extraction_rms_px, vs.extraction_rms_px);
  if (vs.rendered > 0) {
    report_.render_ms = 1e3 * vs.render_seconds / static_cast<double>(vs.rendered);
    report_.extract_ms = 1e3 * vs.extract_seconds / static_cast<double>(vs.rendered);
  }
  return r;
}

// Each rendered frame as options.on_frame takes it: the extracted marker, the observed
// feature line and its samples, the target and a caption.
std::function<void(const RenderedFrame&)> TaskRun::frameWriter(const Observation& ob,
                                                               std::optional<Vec2> target) const {
  return [this, &ob, target](const RenderedFrame& rf) {
    ServoFrameOut out;
    out.index = rf.index;
    out.width = rf.frame->width;
    out.height = rf.frame->height;
    out.rgb = rf.frame->rgb.data();
    if (rf.marker.ok()) out.marker = rf.marker.centroid;
    if (su_.edge) out.edges.push_back({ob.edge_from, ob.edge_to});
    out.edge_points = ob.edge_points;
    out.target = target;
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s  t = %.3f s  frame %ld", task_.name.c_str(), rf.time,
                  rf.index);
    out.caption = buf;
    options_.on_frame(out);
  };
}

void TaskRun::account(const SimulationResult& r) {
  report_.max_damping = std::max(report_.max_damping, r.max_damping);
  report_.frames += r.frames;
  report_.sim_time += r.time;
}

ServoReport TaskRun::finish(ServoReport r) const {
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  return r;
}

}  // namespace servo_detail

}  // namespace viscon
