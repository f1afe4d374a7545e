// MuJoCo behind viscon's own types (DESIGN §7): a model compiled from MJCF text with its
// simulation state. MuJoCo's headers stay inside src/physics/*.cpp; code that needs the raw
// model includes <mujoco/mujoco.h> in its own .cpp and uses model() / data().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "viscon/common/types.h"

struct mjModel_;
struct mjData_;

namespace viscon::physics {

/// The kinds of named MuJoCo objects that ids are looked up for.
enum class ObjectKind { kBody, kJoint, kGeom, kCamera, kActuator, kSite };

/// One contact of the current state, in world coordinates.
struct ContactForce {
  int geom1 = -1, geom2 = -1;  ///< MuJoCo geom ids
  Vec3 position = Vec3::Zero();
  /// Unit contact normal, pointing from geom1 toward geom2 (MuJoCo's convention).
  Vec3 normal = Vec3::Zero();
  /// The force geom1 exerts on geom2, world frame, newtons (normal and friction parts).
  Vec3 force = Vec3::Zero();
  double distance = 0.0;  ///< signed distance; negative: penetration
};

/// An MJCF model compiled by MuJoCo, with one mjData. Move-only; not thread-safe (one
/// simulation per thread).
class Simulation {
 public:
  /// Compiles `mjcf` (the text of an MJCF file). `what` names the model in errors. Throws
  /// InputError with MuJoCo's message when the model does not compile.
  Simulation(const std::string& mjcf, const std::string& what);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  mjModel_* model() { return model_; }
  const mjModel_* model() const { return model_; }
  mjData_* data() { return data_; }
  const mjData_* data() const { return data_; }

  /// The id of the named object; throws InputError naming it when it does not exist.
  int id(ObjectKind kind, const std::string& name) const;

  /// mj_resetData; then mj_forward.
  void reset();
  /// mj_forward: positions, contacts and forces of the current state without stepping.
  void forward();
  /// mj_step `n` times.
  void step(int n = 1);
  double time() const;
  double timestep() const;

  /// Every active contact of the current state (after step or forward). Contacts between
  /// two geoms of `body` subtree are included like any other.
  std::vector<ContactForce> contacts() const;

  /// The full integration state (time, qpos, qvel, act, warm start) for rolling back.
  struct State {
    std::vector<double> values;
  };
  State saveState() const;
  void restoreState(const State& state);

  /// MuJoCo's version string.
  static std::string version();

 private:
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
};

}  // namespace viscon::physics
