# planning tests
viscon_add_test(planning_backprojection_test SOURCES backprojection_test.cpp
                LIBS viscon::planning)
