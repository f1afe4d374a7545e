// A physical plane, e.g. a table top, that P̂ may touch.
#pragma once

#include "viscon/common/types.h"

namespace viscon {

/// The plane n · x = offset (world frame), n a unit normal pointing into free space.
struct ContactPlane {
  Vec3 normal = Vec3::UnitZ();  ///< unit, toward free space
  double offset = 0.0;          ///< metres

  /// Signed distance of x, > 0 on the free side (metres).
  double signedDistance(const Vec3& x) const { return normal.dot(x) - offset; }
  /// Throws InputError unless the normal is finite and unit (to 1e-9) and offset finite.
  void validate() const;
};

}  // namespace viscon
