find_package(CLI11 REQUIRED)
add_executable(viscon_app main.cpp demo_command.cpp demo_report.cpp demo_physics.cpp demo_puma.cpp
               demo_servo.cpp progress.cpp plan_text.cpp render_command.cpp
               integer_option.cpp interrupt.cpp scene_checks.cpp validate_command.cpp
               plan_command.cpp simulate_command.cpp servo_command.cpp
               sweep_command.cpp sweep_generate.cpp sweep_merge.cpp sweep_records.cpp
               sweep_scene.cpp sweep_spec.cpp)
target_compile_definitions(viscon_app PRIVATE
                           VISCON_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                           VISCON_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
set_target_properties(viscon_app PROPERTIES OUTPUT_NAME viscon)
# The sweep file reader uses yaml-cpp through viscon's strict loader (src/common/yaml_document.h),
# and the shard records nlohmann_json.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(viscon_app PRIVATE viscon::viscon CLI11::CLI11 yaml-cpp
                      nlohmann_json::nlohmann_json viscon_executable_flags)
target_include_directories(viscon_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
install(TARGETS viscon_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
