# Modules in layer order; a module links only to those above it.
viscon_add_module(common SOURCES common/error.cpp common/check.cpp common/random.cpp
                  common/text_file.cpp common/spelling.cpp common/output_files.cpp
                  PUBLIC_DEPS Eigen3::Eigen)
find_package(CGAL REQUIRED)
viscon_add_module(geometry
  SOURCES geometry/predicates.cpp geometry/box.cpp geometry/polygon.cpp
          geometry/polygon_with_holes.cpp geometry/ray_shooting.cpp geometry/cspace.cpp
          geometry/cgal_polygon_set.cpp geometry/cgal_minkowski.cpp
          geometry/cgal_subdivision.cpp geometry/ray_insertion.cpp
  PUBLIC_DEPS viscon::common PRIVATE_DEPS CGAL::CGAL)
# GCC 12 reports a false -Wmaybe-uninitialized inside CGAL's Epic_converter once inlined
# (clang has no such option).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(geometry/cgal_polygon_set.cpp geometry/cgal_minkowski.cpp
                              geometry/cgal_subdivision.cpp geometry/ray_insertion.cpp
                              PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
# CGAL single-threaded: its lazy-exact numbers then skip the std::call_once (and the
# futex wake of glibc's pthread_once) on every first exact evaluation, about a fifth of
# planning time. viscon's exact geometry therefore runs on one thread at a time
# (include/viscon/geometry/polygon_set.h); the parallel Monte Carlo trials use doubles only.
set_property(SOURCE geometry/cgal_polygon_set.cpp geometry/cgal_minkowski.cpp
                    geometry/cgal_subdivision.cpp geometry/ray_insertion.cpp
             APPEND PROPERTY COMPILE_DEFINITIONS CGAL_HAS_NO_THREADS)
if(VISCON_SANITIZE)
  # CGAL's arrangement iterators static_cast DCEL records to their derived types, which
  # UBSan's vptr check flags inside CGAL's headers; every other check stays on.
  set_property(SOURCE geometry/cgal_polygon_set.cpp geometry/cgal_minkowski.cpp
                      geometry/cgal_subdivision.cpp geometry/ray_insertion.cpp
               APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
viscon_add_module(camera SOURCES camera/sensor.cpp camera/camera.cpp camera/camera2d.cpp
                  PUBLIC_DEPS viscon::common)
add_subdirectory(surfaces)
add_subdirectory(robot)
add_subdirectory(control)
viscon_add_module(scene SOURCES scene/scene.cpp PUBLIC_DEPS viscon::common)
add_subdirectory(planning)
add_subdirectory(sim)
add_subdirectory(physics)
add_subdirectory(vision)
add_subdirectory(servo)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
viscon_add_module(io SOURCES io/scene_reader.cpp io/plan_json.cpp io/plan_reader.cpp
                  PUBLIC_DEPS viscon::scene viscon::planning
                  PRIVATE_DEPS viscon::geometry viscon::camera yaml-cpp nlohmann_json::nlohmann_json)
add_subdirectory(viz)

# viscon::viscon: everything.
add_library(viscon INTERFACE)
add_library(viscon::viscon ALIAS viscon)
target_link_libraries(viscon INTERFACE viscon::common viscon::geometry viscon::camera
                      viscon::surfaces
                      viscon::robot viscon::control viscon::scene viscon::io viscon::viz
                      viscon::planning viscon::sim viscon::physics viscon::vision viscon::servo)
install(TARGETS viscon EXPORT visconTargets)
