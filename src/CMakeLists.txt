# Modules in layer order; a module links only to those above it.
viscon_add_module(common SOURCES common/error.cpp common/check.cpp
                  PUBLIC_DEPS Eigen3::Eigen)
viscon_add_module(camera SOURCES camera/sensor.cpp camera/camera.cpp camera/camera2d.cpp
                  PUBLIC_DEPS viscon::common)
add_subdirectory(surfaces)

# viscon::viscon: everything.
add_library(viscon INTERFACE)
add_library(viscon::viscon ALIAS viscon)
target_link_libraries(viscon INTERFACE viscon::common viscon::camera viscon::surfaces)
install(TARGETS viscon EXPORT visconTargets)
