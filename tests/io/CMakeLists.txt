viscon_add_test(io_scene_reader_test SOURCES scene_reader_test.cpp
                LIBS viscon::io GTest::gmock)
target_compile_definitions(io_scene_reader_test PRIVATE
                           VISCON_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
find_package(nlohmann_json 3 REQUIRED)
viscon_add_test(io_plan_reader_test SOURCES plan_reader_test.cpp
                LIBS viscon::io GTest::gmock nlohmann_json::nlohmann_json)
target_compile_definitions(io_plan_reader_test PRIVATE
                           VISCON_SIM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/sim/data")
