// The interface of a servo law: measurements in, joint velocity out.
#pragma once

#include <string_view>

#include "viscon/control/correction_step.h"
#include "viscon/control/servo_input.h"

namespace viscon {

/// Where a law stands after one command.
enum class LawStatus {
  kRunning,     ///< keep going
  kDone,        ///< the motion's termination condition fired (goal, end of feature, event)
  kNoImage,     ///< the image of P̂ was lost, or the model puts P̂ behind the camera
  kDegenerate,  ///< the task is ill-posed from this camera (e.g. plane through the centre)
};

std::string_view toString(LawStatus status);

/// One command of a law.
struct LawCommand {
  LawStatus status = LawStatus::kRunning;
  JointVector qdot = JointVector::Zero();  ///< commanded joint rates, rad/s
  CorrectionResult step;                   ///< the correction step behind qdot
  double image_error_px = 0.0;  ///< |corrected image error| in pixels (0 without a frame)
};

/// A servo law (DESIGN §4): given the current measurements, the commanded joint velocity.
/// Laws keep the little state they need between ticks (the previous frame, a convergence
/// count), so one law object drives one motion.
class ServoLaw {
 public:
  virtual ~ServoLaw() = default;
  /// The command for this tick. Must not read anything but `input`.
  virtual LawCommand command(const ServoInput& input) = 0;
};

}  // namespace viscon
