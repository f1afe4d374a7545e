# Runs EXE with ARGS (a ;-list) and fails unless its exit status is EXPECT_RC and it printed
# an error message.
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECT_RC)
  message(FATAL_ERROR "expected exit ${EXPECT_RC}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if("${out}${err}" STREQUAL "")
  message(FATAL_ERROR "no message printed")
endif()
# Optional: EXPECT_MESSAGE, a substring the output must contain (e.g. the offending file).
if(DEFINED EXPECT_MESSAGE)
  string(FIND "${out}${err}" "${EXPECT_MESSAGE}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "output lacks '${EXPECT_MESSAGE}'\nstdout: ${out}\nstderr: ${err}")
  endif()
endif()
