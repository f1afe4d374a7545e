# sim tests
viscon_add_test(sim_model_world_test SOURCES model_world_test.cpp LIBS viscon::sim)
viscon_add_test(sim_release_test SOURCES release_test.cpp LIBS viscon::sim)
viscon_add_test(sim_velocity_policy_test SOURCES velocity_policy_test.cpp LIBS viscon::sim)
viscon_add_test(sim_cone_policy_test SOURCES cone_policy_test.cpp LIBS viscon::sim)
viscon_add_test(sim_adversary_test SOURCES adversary_test.cpp LIBS viscon::sim)
# Its own executable: it replaces the global operator new to count allocations.
viscon_add_test(sim_allocation_test SOURCES allocation_test.cpp
                ${PROJECT_SOURCE_DIR}/tests/common/counting_allocator.cpp LIBS viscon::sim)
# The plan executor, Monte Carlo and the results file (plans in data/, README.md there).
set(sim_test_paths
    VISCON_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    VISCON_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
viscon_add_test(sim_executor_test SOURCES executor_test.cpp LIBS viscon::sim viscon::io GTest::gmock)
target_compile_definitions(sim_executor_test PRIVATE ${sim_test_paths})
viscon_add_test(sim_prepared_plan_test SOURCES prepared_plan_test.cpp
                LIBS viscon::sim viscon::io GTest::gmock)
target_compile_definitions(sim_prepared_plan_test PRIVATE ${sim_test_paths})
viscon_add_test(sim_monte_carlo_test SOURCES monte_carlo_test.cpp
                LIBS viscon::sim viscon::io GTest::gmock)
target_compile_definitions(sim_monte_carlo_test PRIVATE ${sim_test_paths})
find_package(nlohmann_json 3 REQUIRED)
viscon_add_test(sim_results_json_test SOURCES results_json_test.cpp
                LIBS viscon::sim nlohmann_json::nlohmann_json)
# The 1-D vision pipeline on its own (renderer and extraction against closed forms).
viscon_add_test(sim_line_image_test SOURCES line_image_test.cpp LIBS viscon::sim viscon::io)
