# servo: PUMA 560 visual servo tasks (paper §3–5) end to end: the physics servo simulation
# (MuJoCo arm, rendered camera, vision pipeline), task files and the runner behind
# `viscon servo` (DESIGN §7, §8).
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(mujoco REQUIRED)
viscon_add_module(servo
  SOURCES physics_servo_simulation.cpp servo_task.cpp servo_runner.cpp servo_setup.cpp
          servo_observation.cpp servo_law_factory.cpp servo_evaluators.cpp task_reader.cpp
          servo_report.cpp puma_plane_world.cpp
          puma_execution.cpp
  PUBLIC_DEPS viscon::control viscon::physics viscon::vision
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json mujoco::mujoco)
