# viz tests: one file per public header. png_probe.h decodes written PNGs with Cairo and
# cairo_cleanup.cpp frees Cairo's and fontconfig's caches after the last test (for
# LeakSanitizer); the tests link both libraries directly, viscon's public headers never
# include them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VISCON_TEST_CAIRO REQUIRED IMPORTED_TARGET cairo fontconfig)
foreach(name color page_transform scale_bar canvas scene_drawing plan_drawing plan_picture
             paper_figures html_report)
  viscon_add_test(viz_${name}_test SOURCES ${name}_test.cpp cairo_cleanup.cpp
                  LIBS viscon::viz viscon::io PkgConfig::VISCON_TEST_CAIRO GTest::gmock)
  target_compile_definitions(viz_${name}_test PRIVATE
                             VISCON_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/io/data"
                             VISCON_SIM_DATA="${PROJECT_SOURCE_DIR}/tests/sim/data"
                             VISCON_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
endforeach()
