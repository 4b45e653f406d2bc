# Python host tools (metrics, plots), tested with unittest under Debian's /usr/bin/python3,
# which has numpy (the python3 first on a developer's PATH may not).
find_program(DIVEPILOT_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
foreach(suite step_metrics run_metrics plot fault_campaign scenario_info grid_campaign sine_fit version)
  add_test(NAME tools.${suite}
    COMMAND "${DIVEPILOT_DEBIAN_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py" -v)
  set_tests_properties(tools.${suite} PROPERTIES LABELS unit TIMEOUT 600)
endforeach()
# The scenario readers ask divepilot-sim and divepilot (--check --json): this build's.
if(TARGET divepilot-sim AND TARGET divepilot)
  set_tests_properties(tools.fault_campaign PROPERTIES ENVIRONMENT "DIVEPILOT_SIM=$<TARGET_FILE:divepilot-sim>")
  set_tests_properties(tools.scenario_info PROPERTIES
    ENVIRONMENT "DIVEPILOT_SIM=$<TARGET_FILE:divepilot-sim>;DIVEPILOT_FW=$<TARGET_FILE:divepilot>")
endif()
