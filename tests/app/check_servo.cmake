# `viscon servo TASK --world kinematic --json F` must exit 0 for the Type II example, print the
# tracking figures and the drift without correction, and write a viscon-servo/1 report whose
# maximum image error is under 1.5 px and below the drift. With --world auto and --frames, the
# physics world (when offscreen rendering works) must write PNG frames of the guarded stop.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${EXE} servo ${EXAMPLES}/servo_type2.yaml --world kinematic
                        --json ${OUT}/type2.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "servo failed (${rc}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "image error: max [0-9.]+ px, RMS [0-9.]+ px" OR
   NOT out MATCHES "without visual correction: max" OR NOT out MATCHES "damping max")
  message(FATAL_ERROR "unexpected summary:\n${out}")
endif()
file(READ ${OUT}/type2.json report)
string(JSON format GET "${report}" format)
string(JSON outcome GET "${report}" outcome)
string(JSON max GET "${report}" image_error_px max)
string(JSON drift GET "${report}" drift_px max)
if(NOT format STREQUAL "viscon-servo/1" OR NOT outcome STREQUAL "success" OR max GREATER 1.5
   OR NOT drift GREATER max)
  message(FATAL_ERROR "unexpected report:\n${report}")
endif()

execute_process(COMMAND ${EXE} servo ${EXAMPLES}/servo_guarded_stop.yaml --frames ${OUT}/frames
                        --frame-every 4 -q
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "success")
  message(FATAL_ERROR "guarded stop failed (${rc}):\n${out}\n${err}")
endif()
if(err MATCHES "offscreen rendering is unavailable")
  message(STATUS "no offscreen rendering: the kinematic world ran, no frames to check")
else()
  file(GLOB frames ${OUT}/frames/frame_*.png)
  list(LENGTH frames n)
  if(n LESS 3)
    message(FATAL_ERROR "expected PNG frames in ${OUT}/frames, found ${n}")
  endif()
endif()
