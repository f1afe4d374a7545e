viscon_add_test(robot_test
  SOURCES pose_test.cpp joint_limits_test.cpp dh_chain_test.cpp puma560_test.cpp
          manipulability_test.cpp damped_least_squares_test.cpp
  LIBS viscon::robot GTest::gmock)
# Its own executable: it replaces the global operator new to count allocations.
viscon_add_test(robot_allocation_test SOURCES allocation_test.cpp
                ${PROJECT_SOURCE_DIR}/tests/common/counting_allocator.cpp LIBS viscon::robot)
