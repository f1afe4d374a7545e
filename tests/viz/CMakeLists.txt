# viz tests: one file per public header. png_probe.h decodes written PNGs with Cairo (the
# test links it directly; viscon's public headers never include Cairo).
find_package(PkgConfig REQUIRED)
pkg_check_modules(VISCON_TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)
foreach(name page_transform scale_bar canvas scene_drawing plan_drawing)
  viscon_add_test(viz_${name}_test SOURCES ${name}_test.cpp
                  LIBS viscon::viz viscon::io PkgConfig::VISCON_TEST_CAIRO GTest::gmock)
  target_compile_definitions(viz_${name}_test PRIVATE
                             VISCON_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/io/data")
endforeach()
