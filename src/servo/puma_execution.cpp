// The PUMA's executor options, its pre-trial check, and its Monte Carlo.
#include "viscon/servo/puma_execution.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>

#include "viscon/common/check.h"
#include "viscon/common/error.h"
#include "viscon/geometry/segment_distance.h"
#include "viscon/sim/line_image.h"
#include "viscon/vision/frame_overlay.h"

namespace viscon {

physics::PhysicsOptions pumaExecutorOptions(const Scene& scene, const PumaPlaneOptions& puma,
                                            double inflate, bool rendered) {
  physics::PhysicsOptions o;
  o.inflate = inflate;
  o.rendered = rendered;
  o.camera_rate = scene.puma.value_or(ScenePuma{}).camera_rate;
  o.servo_gain = 4.0;
  o.line_pixels = puma.world.width;
  o.calibrated_camera = false;
  o.camera_position_error = puma.model_error.camera_position / scene.puma.value_or(ScenePuma{}).scale;
  o.camera_angle_error = puma.model_error.camera_angle;
  o.world.timestep = puma.world.timestep;
  o.world.speed = puma.speed;
  o.world.robot_radius =
      puma.marker_radius > 0 ? puma.marker_radius : pumaMarkerRadius(scene, puma.world.width);
  return o;
}

namespace {

// The points a trial's P̂ is sure to visit or pass near: the start ball's rim and centre,
// then every step's terminal set (segment ends and midpoints, region vertices), each tagged
// with what names it in a message.
std::vector<std::pair<std::string, Vec2>> visitedPoints(const Scene& scene, const Plan& plan,
                                                        double start_radius) {
  std::vector<std::pair<std::string, Vec2>> out;
  const Vec2 c = scene.uncertainty.start_center;
  out.emplace_back("the start", c);
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4;
    out.emplace_back("the start ball's rim", c + start_radius * Vec2(std::cos(a), std::sin(a)));
  }
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const std::string name = "plan step " + std::to_string(i + 1) + "'s terminal set";
    const PlanStep& s = plan.steps[i];
    for (const Segment& seg : s.expected_segments)
      for (const Vec2& p : {seg.a, Vec2(0.5 * (seg.a + seg.b)), seg.b}) out.emplace_back(name, p);
    for (const PolygonWithHoles& p : s.expected_region.polygons())
      for (const Vec2& v : p.outer().vertices()) out.emplace_back(name, v);
  }
  return out;
}

}  // namespace

void checkReachOnArm(const PumaPlaneWorld& world, const Scene& scene, const Plan& plan,
                    double start_radius) {
  const DlsOptions dls;
  for (const auto& [name, raw] : visitedPoints(scene, plan, start_radius)) {
    const SceneBounds& b = scene.bounds;
    const Vec2 q(std::clamp(raw.x(), b.xmin, b.xmax), std::clamp(raw.y(), b.ymin, b.ymax));
    double sigma = 0;
    const std::optional<JointVector> joints = world.solve(q, world.homeJoints(), &sigma);
    const std::string where = name + " at " + format(q) + " (work cell " +
                              format(world.plane().toWorld(q + scene.robot.point)) + " m)";
    if (!joints)
      throw InputError(where + " is out of the PUMA's reach with the tool across the plane "
                       "(or outside its joint limits); move puma.origin or reduce puma.scale");
    if (sigma < dls.singular_threshold)
      throw InputError(where + " is near a singular configuration of the PUMA (smallest "
                       "singular value " + format(sigma) + " of its Jacobian, below " +
                       format(dls.singular_threshold) + "); move puma.origin");
  }
}

namespace {

bool usesVision(const PlanStep& s) {
  return s.stop == StopOn::kCrossing || s.action != PlanStep::Action::kMove;
}

std::string stepKind(const PlanStep& s) {
  if (s.action == PlanStep::Action::kAlongSurface) return "Type II along " + s.surface;
  if (s.action == PlanStep::Action::kVisualCompliant) return "vision + force";
  return "stopped by crossing " + s.stop_surface;
}

// The points of a step's terminal set: segment ends and midpoints, region vertices.
std::vector<Vec2> terminalPoints(const PlanStep& s) {
  std::vector<Vec2> out;
  for (const Segment& seg : s.expected_segments)
    for (const Vec2& p : {seg.a, Vec2(0.5 * (seg.a + seg.b)), seg.b}) out.push_back(p);
  for (const PolygonWithHoles& p : s.expected_region.polygons())
    for (const Vec2& v : p.outer().vertices()) out.push_back(v);
  return out;
}

// Where P̂'s sphere (radius r) rests near q: pushed off every obstacle it would overlap, to
// 1.05 r from the nearest edge (terminal sets lie on contact edges, where the sphere's centre
// is a radius off the surface; at a concave corner two pushes put it off both edges).
Vec2 restingPoint(const Scene& scene, Vec2 q, double r) {
  for (int pass = 0; pass < 3; ++pass) {
    double best = std::numeric_limits<double>::infinity();
    Vec2 out_normal = Vec2::Zero(), foot = q;
    for (const SceneObstacle& o : scene.obstacles) {
      const std::vector<Vec2>& p = o.polygon;
      double area = 0;
      for (std::size_t i = 0; i < p.size(); ++i) area += cross2(p[i], p[(i + 1) % p.size()]);
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Segment e{p[i], p[(i + 1) % p.size()]};
        const double d = distanceToSegment(q, e);
        if (d >= best) continue;
        const Vec2 t = (e.b - e.a).normalized();
        best = d;
        out_normal = area > 0 ? Vec2(t.y(), -t.x()) : Vec2(-t.y(), t.x());
        const double s = std::clamp((q - e.a).dot(t), 0.0, (e.b - e.a).norm());
        foot = e.a + s * t;
      }
    }
    if (!(best < r)) return q;
    q = foot + 1.05 * r * out_normal;
  }
  return q;
}

// Why P̂ at p (scene coordinates) has no image in `reading` from `camera` (`pixels` cells).
std::string whyUnseen(const Camera2D& camera, int pixels, const LineReading& reading,
                      const Vec2& p, double radius) {
  const std::optional<double> px = camera.projectToPixel(p);
  const double n = pixels;
  if (!px || *px < 0 || *px > n) return "it is outside the camera's field of view";
  const auto [lo, hi] = camera.sensorLimits();
  const double width = 2 * radius * camera.focalLength() / camera.depth(p) * n / (hi - lo);
  if (*px < width || *px > n - width)
    return "its marker touches the end of the image (pixel " + format(*px) + " of " +
           std::to_string(pixels) + ")";
  return "its marker (about " + format(width) + " px wide at depth " + format(camera.depth(p)) +
         ") covers " + format(reading.marker_coverage) +
         " px of the image row, under the quarter pixel the vision pipeline needs: hidden by an "
         "obstacle or the arm, or too small at that depth";
}

}  // namespace

namespace {

// The camera's side of checkViewOnArm: renders P̂ (or the scene without the arm) where a
// step needs it and reads the frame with the executor's vision pipeline.
class ViewCheck {
 public:
  ViewCheck(PumaPlaneWorld& world, const Scene& scene)
      : world_(world), scene_(scene), camera_((world.beginTrial(0), *world.cameraModel())) {
    world_.senseLine(image_, false);  // the arm hidden: the features' images
    empty_ = readLineImage(camera_, image_);
  }

  // The feature `name` in view and found in the frame where its model puts it.
  void feature(const std::string& step, const std::string& name) const {
    for (const SceneFeature& f : scene_.features) {
      if (f.name != name) continue;
      const std::optional<double> px = camera_.projectToPixel(f.point);
      if (!px || *px < 0 || *px > world_.linePixels())
        refuse(step + " watches feature " + name + " at " + format(f.point) +
               ", which is outside the camera's field of view");
      if (!measureFeature(empty_, *px))
        refuse(step + " watches feature " + name + " at " + format(f.point) +
               ", and no edge of the camera's image lies within 3 px of its image (pixel " +
               format(*px) + "): it is hidden");
    }
  }

  // Whether P̂'s image is read with the sphere resting at (near) q; `why` gets the reason
  // when not.
  bool seen(const Vec2& raw, Vec2* at = nullptr, std::string* why = nullptr) {
    const SceneBounds& b = scene_.bounds;
    const Vec2 q = restingPoint(
        scene_, Vec2(std::clamp(raw.x(), b.xmin, b.xmax), std::clamp(raw.y(), b.ymin, b.ymax)),
        world_.markerRadius());
    world_.place(q);
    world_.senseLine(image_, true);
    const LineReading reading = readLineImage(camera_, image_);
    if (at) *at = q;
    if (why && !reading.marker_px)
      *why = whyUnseen(camera_, world_.linePixels(), reading, q + scene_.robot.point,
                       world_.markerRadius());
    return reading.marker_px.has_value();
  }

  // P̂ seen at every one of `points`.
  void seenEverywhere(const std::string& what, const std::vector<Vec2>& points) {
    for (const Vec2& p : points) {
      Vec2 q;
      std::string why;
      if (!seen(p, &q, &why))
        refuse(what + " needs the camera to see P̂ at " + format(q) + " (work cell " +
               format(world_.plane().toWorld(q + scene_.robot.point)) + " m), and " + why);
    }
  }

  [[noreturn]] static void refuse(const std::string& what) {
    throw InputError(what + "; move the camera or puma.origin, or plan without that view");
  }

 private:
  PumaPlaneWorld& world_;
  const Scene& scene_;
  Camera2D camera_;
  LineImage image_;
  LineReading empty_;
};

}  // namespace

void checkViewOnArm(PumaPlaneWorld& world, const Scene& scene, const Plan& plan) {
  if (!scene.camera) return;
  ViewCheck view(world, scene);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    if (!usesVision(s)) continue;
    const std::string step = "plan step " + std::to_string(i + 1) + " (" + stepKind(s) + ")";
    if (s.action == PlanStep::Action::kVisualCompliant) {
      // It converges on its goal: the executor's goal, the first segment's midpoint.
      const Segment& g = s.expected_segments.front();
      view.seenEverywhere(step + " converging on its goal", {Vec2(0.5 * (g.a + g.b))});
      continue;
    }
    view.feature(step, s.action == PlanStep::Action::kAlongSurface ? s.surface : s.stop_surface);
    // A crossing is seen where P̂ reaches the feature's ray, somewhere on its terminal set; a
    // Type II servo needs P̂ from its first frame, somewhere on the previous step's terminal
    // set (its end, in contact, may pass behind the feature's corner: the contact ends it).
    const bool crossing = s.action == PlanStep::Action::kMove;
    if (!crossing && i == 0) continue;  // a start ball: planned in view by the planner
    bool any = false;
    for (const Vec2& p : terminalPoints(crossing ? s : plan.steps[i - 1])) any = any || view.seen(p);
    if (!any)
      ViewCheck::refuse(step + (crossing ? " needs the camera to see P̂ cross the surface of " +
                                               s.stop_surface + ", and P̂ is seen at none of its "
                                         : " needs the camera to see P̂ where it starts, and P̂ "
                                           "is seen at none of step " + std::to_string(i) + "'s ") +
                        "terminal set's ends and midpoints");
  }
}

void checkPlanOnArm(PumaPlaneWorld& world, const Scene& scene, const Plan& plan,
                    double start_radius) {
  checkReachOnArm(world, scene, plan, start_radius);
  checkViewOnArm(world, scene, plan);
}

MonteCarloResults runPumaMonteCarlo(const physics::PhysicsExecutor& executor,
                                    const MonteCarloOptions& options,
                                    const PumaPlaneOptions& puma,
                                    const physics::StepEndHook& on_step_end) {
  const Scene& scene = executor.model().scene();
  return physics::runPhysicsMonteCarlo(
      executor, options,
      [&scene, &puma] { return std::unique_ptr<physics::ExecutionWorld>(new PumaPlaneWorld(scene, puma)); },
      "puma", on_step_end);
}

physics::StepEndHook pumaFrameWriter(const std::string& dir) {
  return [dir](std::uint64_t trial, int step, bool in_set, physics::ExecutionWorld& w) {
    auto* arm = dynamic_cast<PumaPlaneWorld*>(&w);
    VISCON_CHECK(arm != nullptr, "PUMA frames from another world");
    const PumaSnapshot snap = arm->snapshot();
    vision::Overlay o;
    if (snap.marker) o.markers.push_back(*snap.marker);
    if (snap.truth) o.targets.push_back(*snap.truth);
    for (const Vec2& f : snap.features) o.targets.push_back(f);
    const double row = 0.5 * (snap.frame.height - 1);
    o.lines.push_back({Vec2(0, row), Vec2(snap.frame.width - 1, row)});
    char caption[160], name[64];
    std::snprintf(caption, sizeof caption, "trial %llu, %s at t = %.3f s%s, true P^ (%.4f, %.4f)",
                  static_cast<unsigned long long>(trial),
                  step == 0 ? "start" : ("end of step " + std::to_string(step)).c_str(), w.time(),
                  step == 0 ? "" : (in_set ? ", in its terminal set" : ", FAILED"),
                  w.position().x(), w.position().y());
    o.caption = caption;
    std::snprintf(name, sizeof name, "trial%04llu_step%d.png",
                  static_cast<unsigned long long>(trial), step);
    vision::writeOverlayPng((std::filesystem::path(dir) / name).string(),
                            vision::ImageView{snap.frame.width, snap.frame.height,
                                              snap.frame.rgb.data()},
                            o);
  };
}

}  // namespace viscon
