cmake_minimum_required(VERSION 3.25)
project(viscon VERSION 0.1.0 DESCRIPTION "Robot motion planning with visual and physical constraints"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VISCON_BUILD_TESTS "Build the tests" ON)
option(VISCON_BUILD_BENCH "Build the benchmarks" ON)
option(VISCON_BUILD_APPS "Build the viscon command-line tool" ON)
option(VISCON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VISCON_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(VISCON_TCMALLOC "Link viscon's executables with tcmalloc (gperftools) when found" ON)
# The Python module (python/, docs/python.md), built when Python 3 and pybind11 are found.
# Not in sanitizer builds: an instrumented extension cannot load into an uninstrumented
# interpreter.
option(VISCON_PYTHON "Build the Python module viscon when Python 3 and pybind11 are found" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VisconModule)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Warnings and sanitizers apply to viscon's own targets only.
add_library(viscon_build_flags INTERFACE)
target_compile_options(viscon_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                     -Wnon-virtual-dtor)
if(VISCON_SANITIZE)
  target_compile_options(viscon_build_flags INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(viscon_build_flags INTERFACE -fsanitize=address,undefined)
endif()

# The allocator of viscon's executables (the tool, tests, benchmarks; never a library, which
# may be loaded after the process has allocated). The exact geometry allocates and frees
# many small records (lazy-exact numbers, arrangement cells); gperftools' tcmalloc makes
# a fig3-sized backprojection about 2.5x faster than glibc's malloc (docs/BENCHMARKS.md).
# Sanitizer builds keep their own allocator.
add_library(viscon_executable_flags INTERFACE)
target_link_libraries(viscon_executable_flags INTERFACE viscon_build_flags)
if(VISCON_TCMALLOC AND NOT VISCON_SANITIZE)
  find_library(VISCON_TCMALLOC_LIBRARY NAMES tcmalloc_minimal)
  if(VISCON_TCMALLOC_LIBRARY)
    target_link_libraries(viscon_executable_flags INTERFACE
                          "-Wl,--push-state,--no-as-needed" ${VISCON_TCMALLOC_LIBRARY}
                          "-Wl,--pop-state")
    message(STATUS "viscon: executables use tcmalloc (${VISCON_TCMALLOC_LIBRARY})")
  else()
    message(STATUS "viscon: tcmalloc not found; executables use the C library's malloc")
  endif()
endif()

configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/viscon/version.h @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/viscon/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/viscon)

add_subdirectory(src)

if(VISCON_BUILD_APPS)
  add_subdirectory(apps/viscon)
endif()

if(VISCON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(VISCON_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(VISCON_PYTHON AND NOT VISCON_SANITIZE)
  add_subdirectory(python)
endif()

if(VISCON_FUZZ)
  add_subdirectory(fuzz)
endif()

# Installation: headers, libraries and a CMake package (find_package(viscon)).
install(DIRECTORY include/viscon DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT visconTargets NAMESPACE viscon:: FILE visconTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/viscon)
configure_package_config_file(cmake/visconConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/visconConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/viscon)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/visconConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/visconConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/visconConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/viscon)
