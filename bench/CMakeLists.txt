find_package(benchmark REQUIRED)

# viscon_add_bench(NAME SOURCES src... [LIBS t...]) -> build/bench/viscon_bench_<NAME>
function(viscon_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(viscon_bench_${name} ${ARG_SOURCES})
  target_link_libraries(viscon_bench_${name} PRIVATE ${ARG_LIBS} benchmark::benchmark
                        viscon_build_flags)
endfunction()

viscon_add_bench(camera SOURCES camera_bench.cpp LIBS viscon::camera)
viscon_add_bench(robot SOURCES robot_bench.cpp LIBS viscon::robot ${VISCON_KDL_LIBRARY})
viscon_add_bench(geometry SOURCES geometry_bench.cpp LIBS viscon::geometry)
