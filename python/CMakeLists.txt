# The Python module `viscon` (docs/python.md): a pybind11 extension (viscon._viscon) and the
# package around it. Built when Python 3 (interpreter and headers) and pybind11 are found;
# otherwise skipped with a note, and the rest of viscon builds as before.

# Debian's pybind11, NumPy and pytest serve the system interpreter: prefer it to a
# virtualenv or pyenv `python3` earlier in PATH, unless one is named (-DPython3_EXECUTABLE).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "viscon: Python module not built (needs python3-dev and pybind11-dev)")
  return()
endif()
message(STATUS "viscon: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

# The package in the build tree: build/python/viscon/ holds the extension and the .py files,
# so that PYTHONPATH=build/python imports it.
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/viscon)
pybind11_add_module(viscon_python src/module.cpp src/calls.cpp
                    ${PROJECT_SOURCE_DIR}/apps/viscon/scene_checks.cpp)
set_target_properties(viscon_python PROPERTIES OUTPUT_NAME _viscon
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(viscon_python PRIVATE src ${PROJECT_SOURCE_DIR}/apps/viscon)
target_link_libraries(viscon_python PRIVATE viscon::viscon viscon_build_flags)
set(package_files __init__.py sweep_dask.py)
foreach(f ${package_files})
  configure_file(viscon/${f} ${package_dir}/${f} COPYONLY)
endforeach()

# Installed where the interpreter looks under the prefix: Debian's python3 searches
# PREFIX/lib/python3.X/dist-packages for /usr/local (its default scheme posix_local).
if(NOT VISCON_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
            "import sysconfig; p = sysconfig.get_path('platlib', sysconfig.get_default_scheme(), vars={'platbase': '@', 'base': '@'}); p = p[2:]; print(p[6:] if p.startswith('local/') else p)"
    OUTPUT_VARIABLE VISCON_PYTHON_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
set(VISCON_PYTHON_INSTALL_DIR ${VISCON_PYTHON_INSTALL_DIR} CACHE STRING
    "Where the package viscon is installed, relative to the prefix")
install(TARGETS viscon_python LIBRARY DESTINATION ${VISCON_PYTHON_INSTALL_DIR}/viscon)
foreach(f ${package_files})
  install(FILES viscon/${f} DESTINATION ${VISCON_PYTHON_INSTALL_DIR}/viscon)
endforeach()

if(VISCON_BUILD_TESTS)
  add_subdirectory(tests)
endif()
