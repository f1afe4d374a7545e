# Installs viscon into a private prefix, then configures, builds and runs a tiny outside
# project that uses find_package(viscon).
set(consumer_flags "")
if(VISCON_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install_consumer_test
         COMMAND ${CMAKE_COMMAND}
                 -DVISCON_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DCONSUMER_FLAGS=${consumer_flags}
                 -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer_test PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
