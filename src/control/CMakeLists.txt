# control: servo laws (paper §3–5), the correction step and a kinematic servo simulation.
viscon_add_module(control
  SOURCES correction_step.cpp servo_law.cpp contact_plane.cpp type_one_law.cpp
          type_two_law.cpp visual_guarded_stop.cpp vision_force_law.cpp
          servo_simulation.cpp perturbed_model.cpp
  PUBLIC_DEPS viscon::surfaces viscon::robot)
