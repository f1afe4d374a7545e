viscon_add_test(io_scene_reader_test SOURCES scene_reader_test.cpp
                LIBS viscon::io GTest::gmock)
target_compile_definitions(io_scene_reader_test PRIVATE
                           VISCON_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
