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

  # The 4-state observer on every shipped scenario (observer.model = "4state" on the scenario's own
  # vehicle linearisation): no pitch estimate leaves +-pi/2. One test per scenario, so they run in
  # parallel; open-loop and linear-vehicle scenarios report themselves skipped (exit 77).
  file(GLOB_RECURSE _shipped_scenarios CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/sil/scenarios/*.toml")
  list(FILTER _shipped_scenarios EXCLUDE REGEX "\\.autopilot\\.toml$")
  if(NOT TARGET divepilot-design)
    set(_shipped_scenarios "")
  endif()
  foreach(_scenario IN LISTS _shipped_scenarios)
    file(RELATIVE_PATH _name "${CMAKE_SOURCE_DIR}/sil/scenarios" "${_scenario}")
    string(REGEX REPLACE "\\.toml$" "" _name "${_name}")
    string(REPLACE "/" "." _name "${_name}")
    add_test(NAME sil.four_state_pitch_bound.${_name}
      COMMAND "${DIVEPILOT_DEBIAN_PYTHON_SCENARIOS}" "${CMAKE_CURRENT_SOURCE_DIR}/four_state_pitch_bound_test.py"
              "$<TARGET_FILE:divepilot-sim>" "$<TARGET_FILE:divepilot-design>" "${_scenario}")
    set_tests_properties(sil.four_state_pitch_bound.${_name} PROPERTIES
      LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 600)
  endforeach()
endif()
