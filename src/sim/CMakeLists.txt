# sim: executing motions and plans (DESIGN §7). The model world: exact event-driven
# generalized-damper kinematics in the planar C-space; the plan executor and Monte Carlo.
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
viscon_add_module(sim
  SOURCES model_world.cpp motion_task.cpp velocity_policy.cpp cone_policy.cpp adversary.cpp
          watch_geometry.cpp image_model.cpp line_image.cpp trial_errors.cpp vision_force.cpp prepared_plan.cpp
          executor.cpp
          monte_carlo.cpp
          results_json.cpp
  PUBLIC_DEPS viscon::planning
  PRIVATE_DEPS viscon::control TBB::tbb nlohmann_json::nlohmann_json)
