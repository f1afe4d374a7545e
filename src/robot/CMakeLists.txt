# robot: the PUMA 560 and other 6R DH arms. KDL stays private to this module's .cpp files.
find_package(orocos_kdl REQUIRED)
# KDL's package gives a bare library name, not an imported target. Link it by full path so
# that the exported link interface of this static library resolves in a consumer too.
find_library(VISCON_KDL_LIBRARY NAMES ${orocos_kdl_LIBRARIES} HINTS "${orocos_kdl_DIR}/../.."
             REQUIRED DOC "Orocos KDL library (full path)")
viscon_add_module(robot
  SOURCES robot_types.cpp pose.cpp joint_limits.cpp kdl_chain_model.cpp dh_chain.cpp
          kinematics_workspace.cpp puma560.cpp manipulability.cpp damped_least_squares.cpp
  PUBLIC_DEPS viscon::common
  PRIVATE_DEPS ${VISCON_KDL_LIBRARY})
target_include_directories(viscon_robot SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
