find_package(benchmark REQUIRED)

# viscon_add_bench(NAME SOURCES src... [LIBS t...]) -> build/bench/viscon_bench_<NAME>
function(viscon_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(viscon_bench_${name} ${ARG_SOURCES})
  target_link_libraries(viscon_bench_${name} PRIVATE ${ARG_LIBS} benchmark::benchmark
                        viscon_executable_flags)
endfunction()

viscon_add_bench(camera SOURCES camera_bench.cpp LIBS viscon::camera)
viscon_add_bench(robot SOURCES robot_bench.cpp LIBS viscon::robot ${VISCON_KDL_LIBRARY})
viscon_add_bench(geometry SOURCES geometry_bench.cpp LIBS viscon::geometry)
# planning: backprojection, random scenes and critical directions on n-edge scenes, and the
# planner on the examples.
viscon_add_bench(planning SOURCES planning_bench.cpp LIBS viscon::planning viscon::io)
target_compile_definitions(viscon_bench_planning PRIVATE
                           VISCON_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# physics: the planar physics world's rendered 1-D frame, the vision pipeline and whole trials.
viscon_add_bench(physics SOURCES physics_bench.cpp LIBS viscon::physics viscon::io)
target_compile_definitions(viscon_bench_physics PRIVATE
                           VISCON_SIM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/sim/data")

# vision: a rendered 640×480 frame of the PUMA work cell (MuJoCo offscreen) and the marker and
# edge extraction (OpenCV), separately and together.
viscon_add_bench(vision SOURCES vision_bench.cpp LIBS viscon::physics viscon::vision)

# control: the correction step, with ViSP's vpServo as the baseline in the same run. ViSP's
# headers build only as C++17 (and VISPConfig.cmake sets CMAKE_CXX_STANDARD 17 in this
# directory from here on), so its benchmark is a C++17 object library.
find_package(VISP REQUIRED COMPONENTS visp_core visp_visual_features visp_vs)
add_library(control_bench_visp OBJECT control_bench_visp.cpp)
set_target_properties(control_bench_visp PROPERTIES CXX_STANDARD 17)
target_include_directories(control_bench_visp SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
target_link_libraries(control_bench_visp PRIVATE benchmark::benchmark viscon_build_flags)
viscon_add_bench(control SOURCES control_bench.cpp
                 LIBS viscon::control control_bench_visp ${VISP_LIBRARIES})
set_target_properties(viscon_bench_control PROPERTIES CXX_STANDARD 20)
