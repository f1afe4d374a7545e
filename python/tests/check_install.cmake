# Script of python_install: `cmake --install` into a private prefix, then the installed
# package is imported (from outside the build tree) and plans an example.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
set(site ${prefix}/${INSTALL_DIR})
if(NOT EXISTS ${site}/viscon/__init__.py)
  message(FATAL_ERROR "the package is not at ${site}/viscon")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PYTHON} -c
          "import viscon, sys; assert viscon.__file__.startswith(sys.argv[1]), viscon.__file__; p = viscon.plan(viscon.Scene.load(sys.argv[2])); assert p.found, p.status; print(viscon.__file__, p)"
          ${site} ${EXAMPLE}
  WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "${out}")
