# sim: executing motions and plans (DESIGN §7). The model world: exact event-driven
# generalized-damper kinematics in the planar C-space.
viscon_add_module(sim
  SOURCES model_world.cpp motion_task.cpp velocity_policy.cpp adversary.cpp
          watch_geometry.cpp
  PUBLIC_DEPS viscon::planning)
