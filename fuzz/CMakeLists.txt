# libFuzzer targets (clang only) for the three readers of untrusted files: scenes, plans and
# servo tasks. `make asan` builds them inside its sanitizer build (CXX=clang++,
# -DVISCON_SANITIZE=ON -DVISCON_FUZZ=ON) and replays each corpus as a test; scripts/fuzz.sh
# fuzzes each for a while.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VISCON_FUZZ=ON needs clang (CXX=clang++)")
endif()

# Coverage feedback for the readers' own code, not for the rest of the library (whose tests
# run in the same build and would only be slowed down by the counters).
target_compile_options(viscon_common PRIVATE -fsanitize=fuzzer-no-link)
target_compile_options(viscon_scene PRIVATE -fsanitize=fuzzer-no-link)
target_compile_options(viscon_io PRIVATE -fsanitize=fuzzer-no-link)
# (Absolute paths: relative ones would name files of this folder.)
set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/servo/task_reader.cpp
                    ${PROJECT_SOURCE_DIR}/src/servo/servo_task.cpp
             DIRECTORY ${PROJECT_SOURCE_DIR}/src/servo
             APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)

# viscon_add_fuzzer(NAME LIBS t...): fuzz/NAME.cpp, its corpus fuzz/corpus/<NAME less
# _fuzzer>/, and a test that runs every corpus input once and then 2,000 mutations of it
# (seeded, so a run is reproducible) in a scratch folder.
function(viscon_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} viscon_build_flags)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  string(REGEX REPLACE "_fuzzer$" "" corpus ${name})
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/${corpus}_scratch)
  add_test(NAME fuzz_${corpus}_corpus
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                   UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
                   sh -c "rm -rf '${scratch}' && mkdir -p '${scratch}' && exec \"$0\" -seed=1 -runs=2000 -max_len=8192 -malloc_limit_mb=512 -artifact_prefix='${scratch}/' '${scratch}' '${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}'"
                   $<TARGET_FILE:${name}>)
endfunction()

viscon_add_fuzzer(scene_reader_fuzzer LIBS viscon::io)
viscon_add_fuzzer(plan_reader_fuzzer LIBS viscon::io)
viscon_add_fuzzer(servo_task_reader_fuzzer LIBS viscon::servo)
add_custom_target(fuzzers DEPENDS scene_reader_fuzzer plan_reader_fuzzer
                                  servo_task_reader_fuzzer)
