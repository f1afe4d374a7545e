// `viscon servo`: a PUMA 560 visual servo task (paper §3–5) in the kinematic or the MuJoCo
// world, with tracking statistics (docs/SERVO_TASKS.md).
#pragma once

#include <string>

namespace viscon::app {

struct ServoArgs {
  std::string task;     ///< task file (YAML, docs/SERVO_TASKS.md)
  std::string json;     ///< report output (viscon-servo/1 JSON); empty: none
  std::string frames;   ///< folder for rendered PNG frames; empty: none
  int frame_every = 5;  ///< write every n-th rendered frame
  std::string world =
      "auto";          ///< auto (physics when offscreen rendering works), physics, kinematic
  bool quiet = false;  ///< only the outcome line
};

/// Returns 0 when the task succeeded, 5 when it did not (the outcome is printed); throws
/// InputError for bad input (the caller maps it to 2).
int runServo(const ServoArgs& args);

}  // namespace viscon::app
