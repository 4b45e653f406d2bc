# Runs EXE with ARGS and fails unless it exits with status 2, prints nothing on stdout and exactly
# one line on stderr: the bad-input contract of every divepilot binary (cmake/BadInputTests.cmake).
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit status 2, got ${rc}: ${err}")
endif()
if(NOT out STREQUAL "")
  message(FATAL_ERROR "expected nothing on stdout, got: ${out}")
endif()
string(REGEX REPLACE "\n$" "" line "${err}")
if(line STREQUAL "" OR line MATCHES "\n")
  message(FATAL_ERROR "expected exactly one line on stderr, got: '${err}'")
endif()
message(STATUS "exit 2: ${line}")
