# Output files are checked before the work and written all or nothing (issue 15 §3): a bad
# output path fails at once (exit 2, naming the option and the path) with nothing planned
# and nothing written, and an existing file keeps its contents.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

function(expect_refused what expect)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${what}: expected exit 2, got ${rc}\n${out}\n${err}")
  endif()
  string(FIND "${err}" "${expect}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: stderr lacks '${expect}'\n${err}")
  endif()
  # Nothing was planned, simulated or drawn: the summary lines come after the work.
  if(out MATCHES "with sensing|trials in the|wrote")
    message(FATAL_ERROR "${what}: the work ran before the output check\n${out}")
  endif()
  file(GLOB left LIST_DIRECTORIES true ${OUT}/* ${OUT}/.*)
  list(FILTER left EXCLUDE REGEX "/(old\\.json|a_folder)$")
  if(left)
    message(FATAL_ERROR "${what}: files left behind: ${left}")
  endif()
endfunction()

file(WRITE ${OUT}/old.json "old contents")
file(MAKE_DIRECTORY ${OUT}/a_folder)
expect_refused("plan --json missing folder" "--json ${OUT}/missing_dir/x.json: the folder"
               plan ${SCENE} -q --json ${OUT}/missing_dir/x.json)
expect_refused("plan --json ok --png bad" "--png ${OUT}/bad/x.png: the folder"
               plan ${SCENE} -q --json ${OUT}/old.json --png ${OUT}/bad/x.png)
expect_refused("plan --svg a folder" "is a directory"
               plan ${SCENE} -q --svg ${OUT}/a_folder)
expect_refused("plan, one file twice" "the same name is given for two outputs"
               plan ${SCENE} -q --json ${OUT}/p.json --svg ${OUT}/p.json)
expect_refused("simulate --svg missing folder" "--svg ${OUT}/nope/t.svg"
               simulate ${SCENE} --plan ${PLAN} --trials 10 --seed 1 --json ${OUT}/r.json
               --svg ${OUT}/nope/t.svg)
expect_refused("render --png missing folder" "--png ${OUT}/nope/s.png"
               render ${SCENE} --svg ${OUT}/s.svg --png ${OUT}/nope/s.png)
expect_refused("servo --json missing folder" "--json ${OUT}/nope/r.json"
               servo ${TASK} --world kinematic --json ${OUT}/nope/r.json)
file(READ ${OUT}/old.json old)
if(NOT old STREQUAL "old contents")
  message(FATAL_ERROR "old.json was overwritten: ${old}")
endif()

# A run that succeeds writes every file and no temporary.
execute_process(COMMAND ${EXE} render ${SCENE} --svg ${OUT}/s.svg --png ${OUT}/s.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(GLOB temps ${OUT}/.*tmp*)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/s.svg OR NOT EXISTS ${OUT}/s.png OR temps)
  message(FATAL_ERROR "render: rc ${rc}, temporaries '${temps}'\n${out}\n${err}")
endif()

# Bad input found by the planner (a goal edge in free space) is exit 2 with no plan file.
execute_process(COMMAND ${EXE} plan ${BAD_GOAL_SCENE} -q --json ${OUT}/bad_goal.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR EXISTS ${OUT}/bad_goal.json)
  message(FATAL_ERROR "plan with an invalid goal: rc ${rc}, file written?\n${out}\n${err}")
endif()
