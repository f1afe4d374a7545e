viscon_add_module(surfaces
  SOURCES segment_feature.cpp polyline_feature.cpp ellipse_arc_feature.cpp
          feature_curve.cpp occluding_contour.cpp surface_options.cpp surface_pieces.cpp
          visual_surface.cpp visual_surface_queries.cpp point_surface2d.cpp
  PUBLIC_DEPS viscon::camera)
