# sim: executing motions and plans (DESIGN §7). The model world: exact event-driven
# generalized-damper kinematics in the planar C-space.
viscon_add_module(sim
  SOURCES model_world.cpp
  PUBLIC_DEPS viscon::planning)
