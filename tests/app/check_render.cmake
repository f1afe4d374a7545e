# `viscon render SCENE --svg F --png F` must exit 0 and write a complete SVG and a PNG;
# with neither option it writes SCENE's basename with .svg into the current folder.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${EXE} render ${SCENE} --svg ${OUT}/scene.svg --png ${OUT}/scene.png
                         --cspace
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "render failed (${rc}):\n${out}\n${err}")
endif()
foreach(f scene.svg scene.png)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "render wrote no ${OUT}/${f}\n${out}\n${err}")
  endif()
endforeach()
file(READ ${OUT}/scene.svg svg)
string(LENGTH "${svg}" n)
if(n LESS 5000 OR NOT svg MATCHES "</svg>[ \n]*$" OR NOT svg MATCHES "<path")
  message(FATAL_ERROR "scene.svg looks truncated or empty (${n} bytes)")
endif()
# PNG signature and an IHDR of 1520 pixels' width (760 points at 2 pixels per point).
file(READ ${OUT}/scene.png png_head LIMIT 24 HEX)
if(NOT png_head MATCHES "^89504e470d0a1a0a0000000d49484452000005f0")
  message(FATAL_ERROR "scene.png is not a 1520-pixel-wide PNG: ${png_head}")
endif()

get_filename_component(stem ${SCENE} NAME_WE)
execute_process(COMMAND ${EXE} render ${SCENE} WORKING_DIRECTORY ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/${stem}.svg)
  message(FATAL_ERROR "render with no output option wrote no ${OUT}/${stem}.svg (${rc}):\n${out}\n${err}")
endif()
