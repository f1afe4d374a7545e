# planning tests
viscon_add_test(planning_random_scene_test SOURCES random_scene_test.cpp LIBS viscon::planning)
viscon_add_test(planning_critical_directions_test SOURCES critical_directions_test.cpp
                LIBS viscon::planning)
viscon_add_test(planning_backprojection_test SOURCES backprojection_test.cpp
                LIBS viscon::planning)
viscon_add_test(planning_planner_test SOURCES planner_test.cpp LIBS viscon::planning viscon::io)
target_compile_definitions(planning_planner_test PRIVATE
  VISCON_PLANNING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  VISCON_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
viscon_add_test(planning_backprojection_oracle_test SOURCES backprojection_oracle_test.cpp
                LIBS viscon::planning viscon::sim)
viscon_add_test(planning_backprojection_filtered_test SOURCES backprojection_filtered_test.cpp
                LIBS viscon::planning)
viscon_add_test(planning_preimage_exact_test SOURCES preimage_exact_test.cpp
                LIBS viscon::planning viscon::sim viscon::io)
target_compile_definitions(planning_preimage_exact_test PRIVATE
  VISCON_PLANNING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  VISCON_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
viscon_add_test(planning_release_fan_test SOURCES release_fan_test.cpp LIBS viscon::planning)
