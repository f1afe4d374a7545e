viscon_add_test(common_check_test SOURCES check_test.cpp LIBS viscon::common GTest::gmock)
viscon_add_test(common_random_test SOURCES random_test.cpp LIBS viscon::common)
viscon_add_test(common_output_files_test SOURCES output_files_test.cpp
                LIBS viscon::common GTest::gmock)
viscon_add_test(common_spelling_test SOURCES spelling_test.cpp LIBS viscon::common)
viscon_add_test(common_text_file_test SOURCES text_file_test.cpp
                LIBS viscon::common GTest::gmock)
