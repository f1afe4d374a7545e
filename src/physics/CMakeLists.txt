# physics: MuJoCo (rigid bodies, contact, friction) and its offscreen renderer on an EGL
# context (Mesa's surfaceless platform, software rasteriser), behind viscon's own types
# (DESIGN §7). MuJoCo and EGL stay private to this module's .cpp files.
find_package(mujoco REQUIRED)
find_package(TBB REQUIRED)
# Link EGL by full path (as robot does with KDL) so that the exported link interface of this
# static library resolves in a consumer without any find module.
find_library(VISCON_EGL_LIBRARY NAMES EGL REQUIRED DOC "EGL library (full path)")
find_path(VISCON_EGL_INCLUDE_DIR EGL/egl.h REQUIRED DOC "EGL headers")
viscon_add_module(physics
  SOURCES mujoco_simulation.cpp offscreen_renderer.cpp planar_world.cpp physics_executor.cpp
          physics_trial.cpp
          release_detector.cpp puma_world.cpp
  PUBLIC_DEPS viscon::common viscon::sim
  PRIVATE_DEPS mujoco::mujoco ${VISCON_EGL_LIBRARY} TBB::tbb)
target_include_directories(viscon_physics SYSTEM PRIVATE ${VISCON_EGL_INCLUDE_DIR})
# The PUMA 560 work cell (puma_world.cpp) builds its MJCF from the arm's DH table and camera.
target_link_libraries(viscon_physics PUBLIC viscon::robot viscon::camera)
