// The Unimation PUMA 560 (DESIGN §4): its standard DH table, joint limits and named
// configurations.
#pragma once

#include <array>

#include "viscon/robot/dh_chain.h"

namespace viscon::puma560 {

/// The standard DH table (Corke & Armstrong-Hélouvry 1994 consensus kinematics):
/// a = [0, 0.4318, 0.0203, 0, 0, 0] m, d = [0, 0, 0.15005, 0.4318, 0, 0] m,
/// α = [π/2, 0, −π/2, π/2, −π/2, 0] rad, all offsets 0.
std::array<DhLink, kArmJoints> dhTable();

/// Joint limits in the DH convention of dhTable(), degrees: [−160, 160], [−45, 225],
/// [−225, 45], [−110, 170], [−100, 100], [−266, 266]. These are the Unimation ranges
/// written for this DH convention, in which joints 2 and 3 turn the opposite way to the
/// Unimation/VAL convention (so its −225..45 and −45..225 swap and change sign); the same
/// values as the PUMA model of Corke's Robotics Toolbox. See docs/robot.md.
JointLimits jointLimits();

/// The PUMA 560 with tool transform `tool` (default: the tool frame is the flange frame 6).
DhChain model(const Pose& tool = Pose::identity());

/// Zero angles: upper arm horizontal along x, forearm vertical. The wrist is singular
/// (q5 = 0 aligns the axes of joints 4 and 6).
JointVector qz();
/// "Ready": [0, π/2, −π/2, 0, 0, 0], the arm straight up; wrist singular.
JointVector qr();
/// "Stretch": [0, 0, −π/2, 0, 0, 0], the arm stretched out along x: elbow and wrist singular.
JointVector qs();
/// "Nominal": [0, π/4, π, 0, π/4, 0], a non-singular working configuration. Its literal q3 =
/// π lies just outside joint 3's range [−225°, 45°]; the same pose with q3 = −π is inside.
JointVector qn();

}  // namespace viscon::puma560
