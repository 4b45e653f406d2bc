# divepilot_add_cpputest(<target>
#     SOURCES <file>...            test sources (CppUTest TEST_GROUP/TEST)
#     [LIBRARIES <lib>...]         what the tests link against
#     LABELS <label>...            unit | integration | vcan (CTest -L/-LE selects on these)
#     [WRAPPER <cmd>...]           command placed before the test binary, e.g. tools/with-vcan --
#     [PER_GROUP]                  one CTest entry per TEST_GROUP instead of per TEST
#     [TIMEOUT <s>])
#
# Builds a CppUTest executable and, after each build, asks it for its tests (-ln) and writes one
# CTest entry per test with the given labels. This is the gtest_discover_tests pattern: CppUTest's
# own cpputest_buildtime_discover_tests rewrites CTestTestfile.cmake, which drops labels and does
# not know about CMAKE_CROSSCOMPILING_EMULATOR (needed to list and run aarch64 tests under qemu).
set(_DIVEPILOT_DISCOVER_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/CppUTestDiscoverScript.cmake")

# On a kernel with CAN, tools/with-vcan runs every vcan test on the host's one vcan0, so those
# tests must not run at the same time (one takes the link down, others count frames). Without
# CAN each test gets its own User-Mode Linux guest and they may run in parallel.
set(_DIVEPILOT_VCAN_LOCK "")
if(EXISTS /proc/net/protocols)
  file(STRINGS /proc/net/protocols _protocols REGEX "^CAN_RAW ")
  if(_protocols)
    set(_DIVEPILOT_VCAN_LOCK vcan0)
  endif()
endif()

# vcan-tests: everything the tests labelled vcan need. tools/test builds only this target in the dev
# build, whose one job there is the vcan label (ASan cannot run in User-Mode Linux); every other
# label runs in the sanitizer build. A vcan test outside divepilot_add_cpputest adds its binaries.
add_custom_target(vcan-tests)

function(divepilot_add_cpputest target)
  cmake_parse_arguments(ARG "PER_GROUP" "TIMEOUT" "SOURCES;LIBRARIES;LABELS;WRAPPER" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "divepilot_add_cpputest(${target}): SOURCES is required")
  endif()
  if(NOT ARG_LABELS)
    message(FATAL_ERROR "divepilot_add_cpputest(${target}): LABELS is required (unit, integration or vcan)")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)  # a hang guard sized for a loaded machine (and qemu), not a timing claim
  endif()

  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE divepilot_test_main ${ARG_LIBRARIES})
  divepilot_warnings(${target})
  if("vcan" IN_LIST ARG_LABELS)
    add_dependencies(vcan-tests ${target})
  endif()

  set(_include "${CMAKE_CURRENT_BINARY_DIR}/${target}_tests.cmake")
  # Lists travel to the script '|'-separated: a ';' inside one COMMAND argument is not portable.
  string(REPLACE ";" "|" _labels "${ARG_LABELS}")
  string(REPLACE ";" "|" _emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
  string(REPLACE ";" "|" _wrapper "${ARG_WRAPPER}")
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND "${CMAKE_COMMAND}"
      "-DEXECUTABLE=$<TARGET_FILE:${target}>"
      "-DOUTPUT=${_include}"
      "-DPREFIX=${target}"
      "-DLABELS=${_labels}"
      "-DEMULATOR=${_emulator}"
      "-DWRAPPER=${_wrapper}"
      "-DPER_GROUP=${ARG_PER_GROUP}"
      "-DTIMEOUT=${ARG_TIMEOUT}"
      "-DWORKDIR=${CMAKE_SOURCE_DIR}"
      "-DVCAN_LOCK=${_DIVEPILOT_VCAN_LOCK}"
      -P "${_DIVEPILOT_DISCOVER_SCRIPT}"
    BYPRODUCTS "${_include}"
    COMMENT "Listing CppUTest tests of ${target}"
    VERBATIM)
  # A binary that was not built (a partial build) shows up as one failing test, not as an error
  # that stops ctest from running anything.
  set(_guard "${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake")
  file(WRITE "${_guard}"
    "if(EXISTS \"${_include}\")\n"
    "  include(\"${_include}\")\n"
    "else()\n"
    "  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\n"
    "  set_tests_properties(${target}_NOT_BUILT PROPERTIES LABELS \"${ARG_LABELS}\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_guard}")
endfunction()
