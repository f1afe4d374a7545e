viscon_add_test(control_test
  SOURCES correction_step_test.cpp perturbed_model_test.cpp servo_simulation_test.cpp
          type_one_law_test.cpp type_two_law_test.cpp visual_guarded_stop_test.cpp
          vision_force_law_test.cpp
  LIBS viscon::control)
# Its own executable: it replaces the global operator new to count allocations.
viscon_add_test(control_allocation_test SOURCES allocation_test.cpp
                ${PROJECT_SOURCE_DIR}/tests/common/counting_allocator.cpp LIBS viscon::control)

# ViSP as an independent oracle for the eye-to-hand correction. ViSP's headers build only
# as C++17 (VISPConfig.cmake also sets CMAKE_CXX_STANDARD 17 here), viscon's need C++20: the
# ViSP calls live in their own C++17 object library behind a plain interface.
find_package(VISP REQUIRED COMPONENTS visp_core visp_visual_features visp_vs)
add_library(control_visp_oracle OBJECT visp_oracle.cpp)
set_target_properties(control_visp_oracle PROPERTIES CXX_STANDARD 17)
target_include_directories(control_visp_oracle SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
target_link_libraries(control_visp_oracle PRIVATE viscon_build_flags)
viscon_add_test(control_visp_crosscheck_test SOURCES visp_crosscheck_test.cpp
                LIBS viscon::control control_visp_oracle ${VISP_LIBRARIES})
set_target_properties(control_visp_crosscheck_test PROPERTIES CXX_STANDARD 20)
