viscon_add_test(common_check_test SOURCES check_test.cpp LIBS viscon::common GTest::gmock)
viscon_add_test(common_random_test SOURCES random_test.cpp LIBS viscon::common)
