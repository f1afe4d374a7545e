#include "viscon/control/perturbed_model.h"

#include <cmath>

#include "viscon/common/error.h"

namespace viscon {

bool PerturbationOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(link_length_fraction) || link_length_fraction < 0 ||
      !(link_length_fraction < 1))
    return fail("PerturbationOptions.link_length_fraction: expected a number in [0, 1)");
  if (!std::isfinite(joint_offset) || joint_offset < 0)
    return fail("PerturbationOptions.joint_offset: expected a finite number >= 0 (rad)");
  if (!std::isfinite(camera_position) || camera_position < 0)
    return fail("PerturbationOptions.camera_position: expected a finite number >= 0 (m)");
  if (!std::isfinite(camera_angle) || camera_angle < 0)
    return fail("PerturbationOptions.camera_angle: expected a finite number >= 0 (rad)");
  return true;
}

namespace {
Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  for (;;) {
    // One draw per statement: the order in which a call's arguments are evaluated is
    // unspecified (GCC and clang differ), and the model must not depend on the compiler.
    // z, y, x is the order GCC used, which the recorded figures were made with.
    const double z = n(rng);
    const double y = n(rng);
    const double x = n(rng);
    const Vec3 v(x, y, z);
    if (v.norm() > 1e-6) return v.normalized();
  }
}
}  // namespace

DhChain perturbArm(const DhChain& arm, const PerturbationOptions& options, std::mt19937_64& rng,
                   PerturbedModel* record) {
  std::bernoulli_distribution sign(0.5);
  std::uniform_real_distribution<double> offset(-options.joint_offset, options.joint_offset);
  std::array<DhLink, kArmJoints> links = arm.links();
  for (int i = 0; i < kArmJoints; ++i) {
    DhLink& l = links[static_cast<std::size_t>(i)];
    const double scale = 1.0 + (sign(rng) ? 1.0 : -1.0) * options.link_length_fraction;
    l.a *= scale;
    l.d *= scale;
    const double dq = offset(rng);
    l.offset += dq;
    if (record) {
      record->length_scale[static_cast<std::size_t>(i)] = scale;
      record->offset_error[static_cast<std::size_t>(i)] = dq;
    }
  }
  return DhChain(links, arm.limits(), arm.tool(), arm.name() + " (perturbed)");
}

Camera perturbCamera(const Camera& camera, const PerturbationOptions& options, std::mt19937_64& rng,
                     PerturbedModel* record) {
  const Vec3 shift = options.camera_position * randomUnit(rng);
  const Vec3 axis = randomUnit(rng);
  Mat3 orientation;
  orientation << camera.axisI(), camera.axisJ(), camera.axisK();
  const Mat3 turned =
      Eigen::AngleAxisd(options.camera_angle, axis).toRotationMatrix() * orientation;
  if (record) {
    record->camera_shift = shift;
    record->camera_axis = axis;
  }
  return Camera::fromCentre(camera.centre() + shift, turned, camera.focalLength(), camera.sensor());
}

PerturbedModel perturbedModel(const DhChain& arm, const Camera& camera,
                              const PerturbationOptions& options, std::uint64_t seed) {
  std::string why;
  if (!options.isValid(&why)) throw InputError(why);
  std::mt19937_64 rng(seed);
  PerturbedModel out{arm, camera};
  out.arm = perturbArm(arm, options, rng, &out);
  out.camera = perturbCamera(camera, options, rng, &out);
  return out;
}

}  // namespace viscon
