// `viscon simulate`: Monte Carlo execution of a plan file against its scene (DESIGN §7).
#pragma once

#include <cstdint>
#include <string>

namespace viscon::app {

struct SimulateArgs {
  static constexpr long long kMaxTrials = 100000000;       ///< --trials, model world
  static constexpr long long kMaxPhysicsTrials = 1000000;  ///< --trials, physics world
  static constexpr int kMaxThreads = 1024;                 ///< --threads

  std::string scene;       ///< scene file (YAML)
  std::string plan;        ///< plan file (viscon-plan/1 JSON)
  long long trials = 0;    ///< N in [1, kMaxTrials]
  std::uint64_t seed = 1;  ///< S, any 64-bit unsigned value
  std::string world = "model";  ///< model or physics
  std::string images = "rendered";  ///< physics world: rendered or geometric vision
  double inflate = 1.0;  ///< K: every error bound × K
  int threads = 0;       ///< 0: one per core
  std::string json;      ///< results output; empty: none
  std::string svg;       ///< picture output; empty: none
  std::string frames;    ///< --world puma: folder of PNG frames (start and step ends); empty: none
  /// Physics and PUMA worlds: the camera's frames per second, [1, 1000]; 0: the world's own
  /// (100 in the physics world, the scene's puma.camera_rate, default 30, on the PUMA).
  double camera_rate = 0.0;
  bool quiet = false;    ///< no progress bar
};

/// Returns 0 when every trial succeeded, 4 when some failed (the summary lists them);
/// throws InputError for bad input (the caller maps it to 2).
int runSimulate(const SimulateArgs& args);

}  // namespace viscon::app
