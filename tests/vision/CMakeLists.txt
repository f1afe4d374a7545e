viscon_add_test(vision_test SOURCES marker_extractor_test.cpp edge_extractor_test.cpp
                LIBS viscon::vision)
