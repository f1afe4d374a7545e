#include "viscon/control/contact_plane.h"

#include <cmath>

#include "viscon/common/check.h"
#include "viscon/common/error.h"

namespace viscon {

void ContactPlane::validate() const {
  requireFinite(normal, "ContactPlane.normal");
  requireFinite(offset, "ContactPlane.offset");
  if (std::abs(normal.norm() - 1.0) > 1e-9)
    throw InputError("ContactPlane.normal: expected a unit vector, got " + format(normal));
}

}  // namespace viscon
