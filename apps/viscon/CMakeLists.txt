find_package(CLI11 REQUIRED)
add_executable(viscon_app main.cpp demo_fig1.cpp svg_writer.cpp render_command.cpp
               plan_command.cpp simulate_command.cpp)
set_target_properties(viscon_app PROPERTIES OUTPUT_NAME viscon)
target_link_libraries(viscon_app PRIVATE viscon::viscon CLI11::CLI11 viscon_build_flags)
target_include_directories(viscon_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
install(TARGETS viscon_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
