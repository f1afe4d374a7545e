# `viscon render SCENE --plan PLAN` must draw every step of the plan over the scene: more
# shapes than the scene alone, one preimage, cone and expected set per step of the 3-step
# fig3 plan (cross S_A, Type II along it, stick), in both SVG and PNG.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${EXE} render ${SCENE} --svg ${OUT}/scene.svg
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "render without a plan failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${EXE} render ${SCENE} --plan ${PLAN} --svg ${OUT}/plan.svg
                        --png ${OUT}/plan.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "render --plan failed (${rc}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "drew plan .*\\(found, 3 step\\(s\\)\\): 3 preimage\\(s\\), 3 cone\\(s\\), 3 expected set\\(s\\)")
  message(FATAL_ERROR "render --plan did not draw the 3 steps:\n${out}")
endif()
file(READ ${OUT}/scene.svg scene_svg)
file(READ ${OUT}/plan.svg plan_svg)
string(REGEX MATCHALL "<path" scene_paths "${scene_svg}")
string(REGEX MATCHALL "<path" plan_paths "${plan_svg}")
list(LENGTH scene_paths n_scene)
list(LENGTH plan_paths n_plan)
math(EXPR more "${n_plan} - ${n_scene}")
if(more LESS 20 OR NOT plan_svg MATCHES "</svg>[ \n]*$")
  message(FATAL_ERROR "plan.svg has ${n_plan} paths, the scene alone ${n_scene}")
endif()
file(SIZE ${OUT}/plan.png bytes)
file(READ ${OUT}/plan.png head LIMIT 8 HEX)
if(NOT head STREQUAL "89504e470d0a1a0a" OR bytes LESS 20000)
  message(FATAL_ERROR "plan.png is not a real picture (${bytes} bytes)")
endif()
