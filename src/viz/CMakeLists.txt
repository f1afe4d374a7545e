# viz: pictures of scenes, plans and simulations, as SVG and PNG from one Cairo code path.
# Cairo stays private to this module's .cpp files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VISCON_CAIRO REQUIRED cairo fontconfig)
# Link libcairo by full path (as robot does with KDL) so that the exported link interface
# of this static library resolves in a consumer without any find module.
find_library(VISCON_CAIRO_LIBRARY NAMES cairo HINTS ${VISCON_CAIRO_LIBRARY_DIRS} REQUIRED
             DOC "Cairo library (full path)")
find_library(VISCON_FONTCONFIG_LIBRARY NAMES fontconfig HINTS ${VISCON_CAIRO_LIBRARY_DIRS}
             REQUIRED DOC "fontconfig library (full path), for releaseDrawingCaches()")
viscon_add_module(viz
  SOURCES page_transform.cpp scale_bar.cpp canvas.cpp canvas_painter.cpp
          drawing_geometry.cpp scene_drawing.cpp plan_drawing.cpp process_caches.cpp
          plan_picture.cpp paper_figures.cpp html_report.cpp
  PUBLIC_DEPS viscon::geometry viscon::scene viscon::camera viscon::planning
  PRIVATE_DEPS viscon::surfaces ${VISCON_CAIRO_LIBRARY}
               ${VISCON_FONTCONFIG_LIBRARY})
target_include_directories(viscon_viz SYSTEM PRIVATE ${VISCON_CAIRO_INCLUDE_DIRS})
