# divepilot_warnings(<target> [FLIGHT])
# Every target builds warning-free; flight code (firmware/) also rejects implicit narrowing
# and shadowing, the two warnings that have hidden real unit and sign bugs in control code.
# Warnings are errors in the builds tools/test runs (dev, asan, aarch64); the release preset,
# which a user's tools/sil builds, turns that off so a newer compiler's new warning cannot stop it.
option(DIVEPILOT_WERROR "Treat compiler warnings as errors" ON)
function(divepilot_warnings target)
  cmake_parse_arguments(ARG "FLIGHT" "" "" ${ARGN})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(DIVEPILOT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(ARG_FLIGHT)
    target_compile_options(${target} PRIVATE -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion)
  endif()
endfunction()
