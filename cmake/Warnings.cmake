# divepilot_warnings(<target> [FLIGHT])
# Every target builds warning-free; flight code (firmware/) also rejects implicit narrowing
# and shadowing, the two warnings that have hidden real unit and sign bugs in control code.
function(divepilot_warnings target)
  cmake_parse_arguments(ARG "FLIGHT" "" "" ${ARGN})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(ARG_FLIGHT)
    target_compile_options(${target} PRIVATE -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion)
  endif()
endfunction()
