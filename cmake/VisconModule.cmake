# viscon_add_module(NAME SOURCES src... [PUBLIC_DEPS t...] [PRIVATE_DEPS t...])
# Defines the static library viscon_<NAME>, aliased viscon::<NAME>, installed and exported.
# Public headers live in include/viscon/<NAME>/; heavy third-party libraries go in
# PRIVATE_DEPS so that they never reach a public header.
function(viscon_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target viscon_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(viscon::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
                        $<BUILD_INTERFACE:viscon_build_flags>)
  install(TARGETS ${target} EXPORT visconTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()
