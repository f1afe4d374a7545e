// What a servo law may read at each tick of the joint loop: the joint readings, the
// latest camera measurement of P̂ and the contact sensor. Never P̂'s true position.
#pragma once

#include "viscon/common/types.h"
#include "viscon/robot/robot_types.h"

namespace viscon {

/// The latest image of P̂ delivered by the camera (DESIGN §5), possibly a few servo ticks
/// old: it was exposed at capture_time and became available one or more frames later.
struct ImageMeasurement {
  bool valid = false;         ///< false before the first frame and when P̂ is not seen
  Vec2 pixel = Vec2::Zero();  ///< measured (u, v) of P̂, pixels (quantised / noisy)
  double capture_time = 0.0;  ///< exposure time, seconds
  JointVector q_at_capture = JointVector::Zero();  ///< joint readings at exposure (rad)
  long frame = -1;  ///< frame counter, increases by one per delivered frame
};

/// The contact sensor: a normal force against a physical surface.
struct ContactMeasurement {
  bool in_contact = false;  ///< true when the sensed normal force is > 0
  double normal_force = 0;  ///< magnitude of the normal contact force, newtons
};

/// Everything a law receives at one servo tick.
struct ServoInput {
  double time = 0.0;                    ///< seconds since the start of the motion
  JointVector q = JointVector::Zero();  ///< joint readings (encoders), radians
  ImageMeasurement image;
  ContactMeasurement contact;
};

}  // namespace viscon
