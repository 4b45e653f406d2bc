# Runs EXE with ARGS and fails unless it exits with status 2 and prints a message on stderr.
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit status 2, got ${rc}: ${err}")
endif()
if(err STREQUAL "")
  message(FATAL_ERROR "no message on stderr")
endif()
message(STATUS "exit 2: ${err}")
