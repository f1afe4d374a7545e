viscon_add_test(geometry_predicates_test SOURCES predicates_test.cpp LIBS viscon::geometry)
viscon_add_test(geometry_polygon_test SOURCES polygon_test.cpp LIBS viscon::geometry GTest::gmock)
viscon_add_test(geometry_polygon_set_test SOURCES polygon_set_test.cpp
                LIBS viscon::geometry GTest::gmock)
viscon_add_test(geometry_minkowski_test SOURCES minkowski_test.cpp LIBS viscon::geometry)
viscon_add_test(geometry_ray_shooting_test SOURCES ray_shooting_test.cpp LIBS viscon::geometry)
viscon_add_test(geometry_cspace_test SOURCES cspace_test.cpp LIBS viscon::geometry)
viscon_add_test(geometry_subdivision_rays_test SOURCES subdivision_rays_test.cpp LIBS viscon::geometry)
