viscon_add_test(camera_test SOURCES camera_test.cpp LIBS viscon::camera GTest::gmock)
viscon_add_test(camera2d_test SOURCES camera2d_test.cpp LIBS viscon::camera GTest::gmock)

# Independent oracles: ViSP and OpenCV (installed by scripts/install-deps.sh).
find_package(VISP REQUIRED COMPONENTS visp_core visp_visual_features)
viscon_add_test(camera_visp_crosscheck_test SOURCES visp_crosscheck_test.cpp
                LIBS viscon::camera ${VISP_LIBRARIES})
target_include_directories(camera_visp_crosscheck_test SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})

find_package(OpenCV REQUIRED COMPONENTS core calib3d)
viscon_add_test(camera_opencv_crosscheck_test SOURCES opencv_crosscheck_test.cpp
                LIBS viscon::camera ${OpenCV_LIBS})
target_include_directories(camera_opencv_crosscheck_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
