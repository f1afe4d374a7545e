#include "visp_oracle.h"

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

namespace viscon::control_test {

std::array<double, 3> vispEyeToHandVelocity(const std::array<double, 3>& xc,
                                            const std::array<double, 3>& desired_c, int dof,
                                            double gain) {
  vpFeaturePoint s, s_star;
  s.buildFrom(xc[0] / xc[2], xc[1] / xc[2], xc[2]);
  s_star.buildFrom(desired_c[0] / desired_c[2], desired_c[1] / desired_c[2], desired_c[2]);
  vpMatrix eJe(6, static_cast<unsigned>(dof), 0.0);
  for (int i = 0; i < dof; ++i) eJe[static_cast<unsigned>(i)][static_cast<unsigned>(i)] = 1.0;
  vpServo task;
  task.setServo(vpServo::EYETOHAND_L_cVe_eJe);
  task.setInteractionMatrixType(vpServo::CURRENT);
  task.setLambda(gain);
  task.set_cVe(vpVelocityTwistMatrix(vpHomogeneousMatrix(xc[0], xc[1], xc[2], 0, 0, 0)));
  task.set_eJe(eJe);
  task.addFeature(s, s_star);
  const vpColVector v = task.computeControlLaw();
  std::array<double, 3> out{0, 0, 0};
  for (int i = 0; i < dof; ++i) out[static_cast<std::size_t>(i)] = v[static_cast<unsigned>(i)];
  return out;
}

}  // namespace viscon::control_test
