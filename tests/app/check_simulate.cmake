# `viscon simulate SCENE --plan PLAN --trials N --seed S --json F --svg F` must exit 0 for a
# plan that succeeds in every trial, print the summary, and write a results file whose counts
# agree (trials − successes == len(failures)) and a complete SVG; with --inflate 3 it must
# exit 4 and report the failures.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${EXE} simulate ${SCENE} --plan ${PLAN} --trials 2000 --seed 5
                        --json ${OUT}/results.json --svg ${OUT}/trials.svg
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate failed (${rc}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "2000 trials in the model world \\(inflate 1\\): 2000 successes")
  message(FATAL_ERROR "unexpected summary:\n${out}")
endif()
file(READ ${OUT}/results.json results)
string(JSON format GET "${results}" format)
string(JSON trials GET "${results}" trials)
string(JSON successes GET "${results}" successes)
string(JSON failures LENGTH "${results}" failures)
if(NOT format STREQUAL "viscon-results/1" OR NOT trials EQUAL 2000 OR NOT successes EQUAL 2000
   OR NOT failures EQUAL 0)
  message(FATAL_ERROR "unexpected results file:\n${results}")
endif()
file(READ ${OUT}/trials.svg svg)
if(NOT svg MATCHES "</svg>[ \n]*$" OR NOT svg MATCHES "<path")
  message(FATAL_ERROR "trials.svg looks truncated or empty")
endif()

execute_process(COMMAND ${EXE} simulate ${SCENE} --plan ${PLAN} --trials 2000 --seed 5
                        --inflate 3 --json ${OUT}/stress.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 4 OR NOT out MATCHES "failures by step and reason")
  message(FATAL_ERROR "expected exit 4 with failures (${rc}):\n${out}\n${err}")
endif()
file(READ ${OUT}/stress.json results)
string(JSON trials GET "${results}" trials)
string(JSON successes GET "${results}" successes)
string(JSON failures LENGTH "${results}" failures)
math(EXPR missing "${trials} - ${successes} - ${failures}")
if(failures EQUAL 0 OR NOT missing EQUAL 0)
  message(FATAL_ERROR "trials ${trials}, successes ${successes}, failures ${failures}")
endif()
string(JSON reason GET "${results}" failures 0 reason)
string(JSON step GET "${results}" failures 0 step)
if(reason STREQUAL "" OR step LESS 1)
  message(FATAL_ERROR "a failure without its step or reason:\n${results}")
endif()
