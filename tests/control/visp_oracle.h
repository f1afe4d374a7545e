// ViSP's eye-to-hand point-feature servo, behind a plain interface: ViSP's headers build
// only as C++17, viscon's need C++20, so the two never meet in one translation unit.
#pragma once

#include <array>

namespace viscon::control_test {

/// vpServo with EYETOHAND_L_cVe_eJe and the current interaction matrix,
///   q̇ = λ (L cVe eJe)⁺ (s − s*),
/// for the point feature s of the camera-frame point `xc` (metres; ViSP's frame: x right,
/// y down, z along the optical axis) and s* of `desired_c`. The frame e has the camera's
/// axes and sits at the point (cVe a pure translation); eJe selects e's translations
/// along x, y (dof = 2) or x, y, z (dof = 3). Returns q̇ (unused entries 0), m/s in camera
/// axes.
std::array<double, 3> vispEyeToHandVelocity(const std::array<double, 3>& xc,
                                            const std::array<double, 3>& desired_c, int dof,
                                            double gain);

}  // namespace viscon::control_test
