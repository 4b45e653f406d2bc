# divepilot-sim end to end on the host (no CAN needed): the single-process closed loop on the memory
# bus, its run directory, and its command line. (The two-process SIL over vcan is tests/vcan.)
if(TARGET divepilot-sim)
  divepilot_add_cpputest(test_sil_integration
    SOURCES sil_memory_bus_test.cpp
    LABELS integration
    TIMEOUT 900)
  target_compile_definitions(test_sil_integration PRIVATE
    DIVEPILOT_SIM_BIN="$<TARGET_FILE:divepilot-sim>"
    DIVEPILOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(test_sil_integration divepilot-sim)

  # Every shipped scenario resolves (--check --json) to its committed JSON: the rewrite of the
  # shipped files on [scenario] base changed no value, and a change to a base shows where it lands.
  find_program(DIVEPILOT_DEBIAN_PYTHON_SCENARIOS python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  add_test(NAME sil.scenario_json
    COMMAND "${DIVEPILOT_DEBIAN_PYTHON_SCENARIOS}" "${CMAKE_CURRENT_SOURCE_DIR}/scenario_json_test.py"
            "$<TARGET_FILE:divepilot-sim>")
  set_tests_properties(sil.scenario_json PROPERTIES LABELS integration TIMEOUT 300)
endif()
