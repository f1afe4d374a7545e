// The controller's wrong model of the arm and camera, for robustness runs (DESIGN §4).
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>

#include "viscon/camera/camera.h"
#include "viscon/robot/dh_chain.h"

namespace viscon {

/// How wrong the controller's model is.
struct PerturbationOptions {
  double link_length_fraction = 0.02;           ///< every non-zero a_i, d_i scaled by 1 ± this
  double joint_offset = 0.0174532925199432957;  ///< offsets uniform in ±this (rad; 1°)
  double camera_position = 0.01;                ///< camera centre moved by exactly this (m)
  double camera_angle = 0.0174532925199432957;  ///< camera turned by exactly this (rad)

  /// True iff every field is finite and >= 0 (and the fraction < 1).
  bool isValid(std::string* why = nullptr) const;
};

/// A perturbed arm and camera and the perturbation drawn.
struct PerturbedModel {
  DhChain arm;
  Camera camera;
  std::array<double, kArmJoints> length_scale{};  ///< factor applied to a_i and d_i
  std::array<double, kArmJoints> offset_error{};  ///< added joint offsets, radians
  Vec3 camera_shift = Vec3::Zero();               ///< centre displacement, metres
  Vec3 camera_axis = Vec3::UnitZ();               ///< unit axis of the camera rotation
};

/// `arm` with every non-zero link length a_i and offset d_i multiplied by (1 ± f), the
/// sign drawn per parameter, and each joint offset increased by a uniform draw in
/// ±joint_offset. Tool transform, limits and twists α_i are kept. Fills the arm fields of
/// *record when not null.
DhChain perturbArm(const DhChain& arm, const PerturbationOptions& options, std::mt19937_64& rng,
                   PerturbedModel* record = nullptr);

/// `camera` with its centre moved by camera_position along a random unit direction and
/// its orientation (I, J, K) turned by camera_angle about a random unit axis through the
/// centre. Focal length and sensor are kept.
Camera perturbCamera(const Camera& camera, const PerturbationOptions& options, std::mt19937_64& rng,
                     PerturbedModel* record = nullptr);

/// Both, from one seed (reproducible). Throws InputError on invalid options.
PerturbedModel perturbedModel(const DhChain& arm, const Camera& camera,
                              const PerturbationOptions& options, std::uint64_t seed);

}  // namespace viscon
