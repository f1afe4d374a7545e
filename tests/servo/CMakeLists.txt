# The MuJoCo work cell, the servo task reader and runner (kinematic world, fast), and the
# end-to-end physics runs (MuJoCo + rendered frames + OpenCV; skipped without offscreen
# rendering).
viscon_add_test(servo_test SOURCES puma_world_test.cpp servo_task_test.cpp
                LIBS viscon::servo viscon::robot)
target_compile_definitions(servo_test PRIVATE VISCON_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
viscon_add_test(servo_physics_test SOURCES physics_servo_test.cpp LIBS viscon::servo)
target_compile_definitions(servo_physics_test PRIVATE VISCON_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
viscon_add_test(servo_puma_plane_test SOURCES puma_plane_world_test.cpp
                LIBS viscon::servo viscon::io)
target_compile_definitions(servo_puma_plane_test PRIVATE
                           VISCON_SIM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/sim/data"
                           VISCON_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
