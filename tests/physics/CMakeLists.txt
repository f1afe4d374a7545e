# physics tests: MuJoCo worlds, offscreen rendering, the physics executor.
set(physics_test_paths
    VISCON_SIM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/sim/data"
    VISCON_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
viscon_add_test(physics_planar_world_test SOURCES planar_world_test.cpp
                LIBS viscon::physics viscon::io)
target_compile_definitions(physics_planar_world_test PRIVATE ${physics_test_paths})
viscon_add_test(physics_executor_test SOURCES physics_executor_test.cpp
                LIBS viscon::physics viscon::io)
target_compile_definitions(physics_executor_test PRIVATE ${physics_test_paths})
viscon_add_test(physics_release_detector_test SOURCES release_detector_test.cpp
                LIBS viscon::physics viscon::io)
target_compile_definitions(physics_release_detector_test PRIVATE ${physics_test_paths})
