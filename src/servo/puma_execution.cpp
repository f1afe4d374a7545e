// The PUMA's executor options, its pre-trial check, and its Monte Carlo.
#include "viscon/servo/puma_execution.h"

#include <cmath>
#include <numbers>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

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
  o.world.timestep = puma.world.timestep;
  o.world.speed = puma.speed;
  o.world.robot_radius = puma.marker_radius > 0 ? puma.marker_radius : pumaMarkerRadius(scene);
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

void checkPlanOnArm(const PumaPlaneWorld& world, const Scene& scene, const Plan& plan,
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

MonteCarloResults runPumaMonteCarlo(const physics::PhysicsExecutor& executor,
                                    const MonteCarloOptions& options,
                                    const PumaPlaneOptions& puma) {
  const Scene& scene = executor.model().scene();
  return physics::runPhysicsMonteCarlo(
      executor, options,
      [&scene, &puma] { return std::unique_ptr<physics::ExecutionWorld>(new PumaPlaneWorld(scene, puma)); },
      "puma");
}

}  // namespace viscon
