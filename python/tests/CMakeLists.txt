# The pytest suite of the Python module, one ctest test per file. It compares the module
# with the command line (VISCON_EXE) on the examples, so it needs the viscon tool too.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy"
                RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(pytest_missing OR NOT VISCON_BUILD_APPS)
  message(STATUS "viscon: Python tests not registered (need python3-pytest, python3-numpy "
                 "and the viscon tool)")
  return()
endif()
set(python_test_env
    PYTHONPATH=${CMAKE_BINARY_DIR}/python
    PYTHONDONTWRITEBYTECODE=1
    VISCON_EXE=$<TARGET_FILE:viscon_app>
    VISCON_SOURCE_DIR=${PROJECT_SOURCE_DIR})
foreach(name scene plan simulate errors threads sweep_dask)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_test_env}" TIMEOUT 120)
endforeach()
# `cmake --install` puts the package where the interpreter finds it under the prefix.
add_test(NAME python_install
         COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install
                 -DINSTALL_DIR=${VISCON_PYTHON_INSTALL_DIR} -DPYTHON=${Python3_EXECUTABLE}
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/fig4.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(python_install PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
