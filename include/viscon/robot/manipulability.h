// Yoshikawa's manipulability measure and its translational and rotational parts.
#pragma once

#include "viscon/robot/robot_types.h"

namespace viscon {

/// Yoshikawa manipulability w = sqrt(det(J Jᵀ)) of a geometric Jacobian J = [J_v; J_ω]
/// (rows: linear then angular), and of its two blocks.
struct Manipulability {
  double yoshikawa = 0.0;      ///< sqrt(det(J Jᵀ)) = |det J| for the 6×6 J
  double translational = 0.0;  ///< sqrt(det(J_v J_vᵀ)), J_v = rows 0–2 (depends on P̂)
  double rotational = 0.0;     ///< sqrt(det(J_ω J_ωᵀ)), J_ω = rows 3–5
};

/// The three measures of `jacobian` (e.g. DhChain::pointJacobian). Each is ≥ 0 and 0 at a
/// singularity of that block. Allocation-free. Throws InputError on a non-finite entry.
Manipulability manipulability(const Mat6& jacobian);

/// sqrt(det(J Jᵀ)) of a 3×6 block (e.g. the position Jacobian). Allocation-free.
double yoshikawaMeasure(const Mat36& jacobian);

}  // namespace viscon
