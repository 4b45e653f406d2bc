# Run at build time by divepilot_add_cpputest: lists the tests of one CppUTest binary and writes
# the CTest include file. Inputs: EXECUTABLE OUTPUT PREFIX LABELS EMULATOR WRAPPER PER_GROUP
# TIMEOUT WORKDIR (lists are |-separated).
cmake_policy(SET CMP0057 NEW)  # IN_LIST in script mode
foreach(_v LABELS EMULATOR WRAPPER)
  string(REPLACE "|" ";" ${_v} "${${_v}}")
endforeach()

execute_process(
  COMMAND ${EMULATOR} "${EXECUTABLE}" -ln
  OUTPUT_VARIABLE _listing
  ERROR_VARIABLE _err
  RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "could not list the tests of ${EXECUTABLE} (exit ${_rc}): ${_err}")
endif()
separate_arguments(_entries UNIX_COMMAND "${_listing}")
list(SORT _entries)

set(_out "# Generated from ${EXECUTABLE} -ln; do not edit.\n")
set(_seen_groups "")
set(_count 0)
foreach(_entry IN LISTS _entries)
  string(FIND "${_entry}" "." _dot)
  if(_dot LESS 1)
    continue()
  endif()
  string(SUBSTRING "${_entry}" 0 ${_dot} _group)
  math(EXPR _after "${_dot} + 1")
  string(SUBSTRING "${_entry}" ${_after} -1 _name)
  if(PER_GROUP)
    if(_group IN_LIST _seen_groups)
      continue()
    endif()
    list(APPEND _seen_groups "${_group}")
    set(_test "${PREFIX}.${_group}")
    set(_select "-sg;${_group}")
  else()
    set(_test "${PREFIX}.${_group}.${_name}")
    # -sg/-sn are CppUTest's exact-match group and name filters.
    set(_select "-sg;${_group};-sn;${_name}")
  endif()
  set(_cmd ${WRAPPER} ${EMULATOR} "${EXECUTABLE}" -v ${_select})
  set(_args "")
  foreach(_a IN LISTS _cmd)
    string(APPEND _args " [==[${_a}]==]")
  endforeach()
  string(APPEND _out "add_test([==[${_test}]==]${_args})\n")
  list(JOIN LABELS ";" _labels)
  string(APPEND _out "set_tests_properties([==[${_test}]==] PROPERTIES LABELS [==[${_labels}]==] TIMEOUT ${TIMEOUT} WORKING_DIRECTORY [==[${WORKDIR}]==])\n")
  math(EXPR _count "${_count} + 1")
endforeach()
if(_count EQUAL 0)
  message(FATAL_ERROR "${EXECUTABLE} lists no tests")
endif()
file(WRITE "${OUTPUT}" "${_out}")
