# Fuzz targets (clang only): configure with CXX=clang++ -DVISCON_FUZZ=ON. scripts/fuzz.sh
# builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VISCON_FUZZ=ON needs clang (CXX=clang++)")
endif()
add_executable(scene_reader_fuzzer scene_reader_fuzzer.cpp)
target_link_libraries(scene_reader_fuzzer PRIVATE viscon::io viscon_build_flags)
target_compile_options(scene_reader_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(scene_reader_fuzzer PRIVATE -fsanitize=fuzzer)
