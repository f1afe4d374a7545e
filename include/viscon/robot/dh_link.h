// One link of a serial chain in the standard Denavit–Hartenberg convention.
#pragma once

namespace viscon {

/// One revolute link in the standard (distal) Denavit–Hartenberg convention. The transform
/// from frame i−1 to frame i for joint angle q is
///   A_i(q) = Rot_z(q + offset) · Trans_z(d) · Trans_x(a) · Rot_x(alpha).
/// Lengths in metres, angles in radians. `offset` models a joint zero that differs from
/// the DH zero (e.g. an encoder calibration error); it is 0 for the nominal PUMA 560.
struct DhLink {
  double a = 0.0;       ///< link length along x_i, metres
  double alpha = 0.0;   ///< link twist about x_i, radians
  double d = 0.0;       ///< link offset along z_{i−1}, metres
  double offset = 0.0;  ///< joint angle offset, radians (θ_i = q_i + offset)
};

}  // namespace viscon
