# surfaces tests: one file per public header (visual_surface.h has one per query family).
foreach(name segment_feature polyline_feature ellipse_arc_feature feature_curve
             occluding_contour surface_options visual_surface visual_surface_witness
             visual_surface_queries visual_surface_band point_surface2d)
  viscon_add_test(surfaces_${name}_test SOURCES ${name}_test.cpp
                  LIBS viscon::surfaces GTest::gmock)
endforeach()
