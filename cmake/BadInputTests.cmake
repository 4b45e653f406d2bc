# divepilot_bad_input_tests(PREFIX TARGET LABEL "Name|arg;arg" ...): one CTest test per case,
# PREFIX.BadInput<Name>, running TARGET with the args and requiring exit status 2 with exactly one
# line on stderr and nothing on stdout (cmake/ExpectExit2Script.cmake).
set(DIVEPILOT_EXPECT_EXIT_2 "${CMAKE_CURRENT_LIST_DIR}/ExpectExit2Script.cmake")

function(divepilot_bad_input_tests prefix target label)
  # ARGV<i> keeps each case whole (ARGN would split it at its ';').
  math(EXPR last "${ARGC} - 1")
  foreach(i RANGE 3 ${last})
    set(bad "${ARGV${i}}")
    string(REPLACE "|" ";" parts "${bad}")
    list(GET parts 0 name)
    list(SUBLIST parts 1 -1 args)
    add_test(NAME ${prefix}.BadInput${name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${target}> "-DARGS=${args}" -P ${DIVEPILOT_EXPECT_EXIT_2})
    set_tests_properties(${prefix}.BadInput${name} PROPERTIES LABELS ${label})
  endforeach()
endfunction()
