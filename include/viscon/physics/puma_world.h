// The PUMA 560 work cell in MuJoCo (DESIGN §7): an MJCF model generated from the arm's DH
// table, a table with a block that has a hole in it, a goal mark, a fixed camera, and the
// arm's joint servo.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "viscon/camera/camera.h"
#include "viscon/common/types.h"
#include "viscon/physics/offscreen_renderer.h"
#include "viscon/robot/dh_chain.h"

namespace viscon::physics {

class Simulation;

/// A straight edge of the work cell (world frame, metres).
struct CellEdge {
  Vec3 from = Vec3::Zero();
  Vec3 to = Vec3::Zero();
};

/// The work cell in the arm's base frame (= world frame), metres. The table is a box whose
/// top face is z = table_top; the block stands on it: a square ring (outer size
/// block_size, a square through-hole of side hole_size in the middle); the goal mark is a
/// thin green disc on the table top.
struct WorkCell {
  double table_top = -0.15;                  ///< z of the table top
  Vec2 table_centre = Vec2(0.70, -0.15);     ///< x, y of the table's centre
  Vec2 table_half_size = Vec2(0.35, 0.45);   ///< half extents in x, y (> 0)
  Vec2 block_centre = Vec2(0.50, 0.02);      ///< x, y of the block's centre
  Vec3 block_size = Vec3(0.16, 0.30, 0.06);  ///< full extents x, y and height (> 0)
  double hole_size = 0.05;                   ///< side of the square hole, < block x and y
  Vec2 goal_mark = Vec2(0.66, -0.22);        ///< x, y of the goal mark's centre
  double goal_mark_radius = 0.008;           ///< metres (> 0)
  double friction = 0.3;                     ///< sliding friction, tool tip on the cell

  /// Throws InputError naming the field unless every size is finite and positive, the hole
  /// fits inside the block, the block and goal mark lie on the table.
  void validate() const;

  /// z of the block's top face.
  double blockTop() const { return table_top + block_size.z(); }
  /// A named top edge of the block: "block_px", "block_nx", "block_py", "block_ny" (the top
  /// edge of the outer face whose outward normal is +x, −x, +y, −y), or "hole_px" … "hole_ny"
  /// (the top edges of the hole, named by the normal pointing into the hole's free space).
  /// Each runs in the positive direction of its axis. Nothing for another name.
  std::optional<CellEdge> edge(const std::string& name) const;
  /// The centre of the goal mark's visible face (the disc is 0.4 mm thick, lying on the
  /// table top).
  Vec3 goalMark() const { return Vec3(goal_mark.x(), goal_mark.y(), table_top + 0.0004); }
};

/// How MuJoCo makes the arm follow the commanded joint rates, and the model's options.
/// Each joint has a position actuator (gain kp, target q_ref) and a velocity actuator (gain
/// kv, target q̇): τ = kp (q_ref − q) + kv (q̇_cmd − q̇), with q_ref the integral of the
/// commanded q̇. Gravity is off: the joint servo is taken to compensate it exactly, as the
/// PUMA's own joint controllers do, so that what remains is the servo's lag and compliance.
/// kv is small on purpose: with the tool pressed on the table the velocity feed-forward
/// pushes with about kv/ℓ² · v_n (ℓ ~ 0.5 m the lever), a direct path from a force law's
/// commanded normal speed to the sensed force; kv = 30 keeps that path's gain below 1 for
/// the vision + force law's k_f = 0.005 (m/s)/N (docs/SERVO_TASKS.md).
struct PumaWorldOptions {
  WorkCell cell;
  Vec3 point_in_tool = Vec3(0, 0, 0.1);  ///< P̂ in the tool frame: the marker's centre
  double marker_radius = 0.008;          ///< the red marker sphere at P̂ (metres, > 0); it is
                                         ///< also the contact geometry of the tool tip
  double kp = 2000;                      ///< N·m/rad (> 0)
  double kv = 30;                        ///< N·m·s/rad (> 0); see above
  double armature = 0.1;                 ///< reflected rotor inertia per joint, kg·m² (> 0)
  double timestep = 0.0005;              ///< MuJoCo step, seconds (> 0)
  int width = 640;                       ///< offscreen buffer / rendered image, pixels
  int height = 480;
  int samples = 4;  ///< multisampling of the rendered image

  /// Throws InputError naming the field unless every option is valid.
  void validate() const;
};

/// The MJCF text of the PUMA work cell. The arm's bodies follow the standard DH table of
/// `arm`: the body of link i carries joint i (a hinge about its z axis, the axis z_{i−1})
/// and places link i+1 at A_i(0) = Rot_z(offset_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i), so
/// MuJoCo's qpos equals the DH joint vector q and the site "phat" is at
/// T_0←tool(q) · point_in_tool. Links are capsules along d_i and a_i; joints are limited to
/// arm.limits(); the camera "camera" is `camera` (MuJoCo camera axes x = I, y = J, z = K,
/// fovy from the sensor height; square pixels and a centred principal point required).
/// Throws InputError on invalid options or a camera MuJoCo cannot represent.
std::string pumaMjcf(const DhChain& arm, const Camera& camera, const PumaWorldOptions& options);

/// The arm's part of pumaMjcf, to be written inside `<worldbody>`: the bodies link1 … link6
/// and the tool body with the red sphere "tip" (radius marker_radius, centred on P̂; its
/// contact attributes `tip_contact`, e.g. condim and friction), the thin shaft to it, the
/// site "phat" at P̂ and the site "wrist" at the tool frame's origin. Uses the material
/// "marker", which the caller's `<asset>` defines.
std::string pumaArmMjcf(const DhChain& arm, const Vec3& point_in_tool, double marker_radius,
                        const std::string& tip_contact);
/// The arm's joint servo: a position actuator "servo_q<i>" (gain kp) and a velocity
/// actuator "rate_q<i>" (gain kv) per joint, the whole `<actuator>` element.
std::string pumaActuatorMjcf(double kp, double kv);

/// Normal force on the tool tip (the marker sphere) from the table and the block.
struct TipContact {
  bool in_contact = false;
  double normal_force = 0;  ///< newtons, sum over the tip's contacts
};

/// The PUMA work cell running in MuJoCo: the *true* world of a physics servo simulation.
/// Holds the simulation state; not thread-safe; move-only.
class PumaWorld {
 public:
  /// Compiles pumaMjcf(arm, camera, options). The renderer is created on first render().
  PumaWorld(const DhChain& arm, const Camera& camera, const PumaWorldOptions& options = {});
  ~PumaWorld();
  PumaWorld(PumaWorld&&) noexcept;
  PumaWorld& operator=(PumaWorld&&) noexcept;

  const PumaWorldOptions& options() const { return options_; }
  const Camera& camera() const { return camera_; }
  const std::string& mjcf() const { return mjcf_; }
  Simulation& simulation() { return *sim_; }

  /// Resets time to 0 and puts the arm at rest at q (servo target q, rate 0).
  void reset(const JointVector& q);
  /// The joint readings (MuJoCo's qpos), radians.
  JointVector joints() const;
  /// Joint rates, rad/s.
  JointVector jointRates() const;
  /// Sets the joint servo: target q_ref and feed-forward rate qdot.
  void command(const JointVector& q_ref, const JointVector& qdot);
  /// Advances `steps` MuJoCo steps.
  void step(int steps = 1);
  double time() const;
  /// The true P̂ (site "phat"), world metres, of the current state. Ground truth for
  /// analysis and tests, never for a controller.
  Vec3 truePoint() const;
  /// The force sensor: normal force between the tool tip and the table or block.
  TipContact contact() const;

  /// Renders the camera at the current state (offscreenAvailable() must hold: InputError
  /// otherwise). The image is options().width × height.
  void render(Frame& frame);

 private:
  PumaWorldOptions options_;
  Camera camera_;
  std::string mjcf_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  int camera_id_ = -1;
  int site_id_ = -1;
  int tip_geom_ = -1;
  int first_actuator_ = 0;
};

}  // namespace viscon::physics
