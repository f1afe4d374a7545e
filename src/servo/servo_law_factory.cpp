// A servo task's law, built on what the controller observed and its (wrong) model of the arm
// and camera: Type I, Type II, the visual guarded stop, or vision + force.
#include "servo_run.h"
#include "viscon/control/type_one_law.h"
#include "viscon/control/type_two_law.h"
#include "viscon/control/visual_guarded_stop.h"

namespace viscon::servo_detail {

std::unique_ptr<ServoLaw> makeImageLaw(const ServoTask& task, const PerturbedModel& model,
                                       const VisualSurface& observed, const Observation& ob,
                                       double gain) {
  CorrectionOptions c;
  c.gain = gain;
  CorrectionStep step(model.arm, model.camera, task.point_in_tool, c);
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
      const double tau1 = observed.imageDistance(model.camera.fromPixel(ob.marker)).tau;
      return std::make_unique<TypeTwoLaw>(std::move(step), observed, tau1, o);
    }
    case ServoLawKind::kGuardedStop:
      return std::make_unique<VisualGuardedStop>(std::move(step), observed, task.velocity);
    case ServoLawKind::kVisionForce:
      break;
  }
  return nullptr;
}

std::optional<Vec2> typeTwoTarget(const ServoTask& task, const Camera& model_camera,
                                  const VisualSurface& observed, const Observation& ob) {
  if (task.law != ServoLawKind::kTypeTwo) return std::nullopt;
  const double tau1 = observed.imageDistance(model_camera.fromPixel(ob.marker)).tau;
  const ImageCoords x = observed.image(tau1);
  return model_camera.toPixel(Vec2(x.xi, x.xj));
}

std::unique_ptr<VisionForceLaw> makeVisionForceLaw(const ServoTask& task, const ServoSetup& su,
                                                   int n, const Vec3& nominal,
                                                   const Vec2& goal_px) {
  VisionForceOptions vo;
  vo.nominal = nominal;
  vo.desired_force = task.desired_force;
  vo.converged_px = task.converged_px;
  // Ten models in turn over the starts.
  const std::uint64_t seed =
      task.model_seed == 0 ? 0 : task.model_seed + static_cast<std::uint64_t>(n % 10);
  const PerturbedModel m = controllerModel(task, su.arm, seed);
  CorrectionOptions co;
  co.gain = task.gain;
  return std::make_unique<VisionForceLaw>(CorrectionStep(m.arm, m.camera, task.point_in_tool, co),
                                          su.plane, goal_px, vo);
}

}  // namespace viscon::servo_detail
