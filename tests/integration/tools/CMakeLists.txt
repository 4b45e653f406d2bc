# Timeouts below are hang guards, not timing claims: generous, so a loaded machine (a parallel
# build, another User-Mode Linux guest) does not fail a test that is only slow.
# The entry scripts of tools/: the package list of the bootstrap and the virtual-CAN runner.
divepilot_add_cpputest(test_bootstrap
  SOURCES bootstrap_test.cpp
  LABELS integration)
target_compile_definitions(test_bootstrap PRIVATE DIVEPILOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The runner's own tests boot their guests themselves (no WRAPPER); label vcan keeps them out of
# the asan build, whose tests must not need virtual CAN.
divepilot_add_cpputest(test_with_vcan
  SOURCES with_vcan_test.cpp
  LABELS vcan
  TIMEOUT 600)
target_compile_definitions(test_with_vcan PRIVATE DIVEPILOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# tools/sil end to end with this build's binaries (no bootstrap or build inside the test): over
# vcan (two processes, through tools/with-vcan; not under ASan, which cannot run in UML) and on the
# memory bus (one process).
if(TARGET divepilot AND TARGET divepilot-sim)
  find_program(DIVEPILOT_DEBIAN_PYTHON_SIL python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  foreach(bus can memory)
    add_test(NAME tools_sil.${bus}
      COMMAND "${DIVEPILOT_DEBIAN_PYTHON_SIL}" "${CMAKE_CURRENT_SOURCE_DIR}/sil_command_test.py" "${CMAKE_BINARY_DIR}" ${bus})
    if(bus STREQUAL "can")
      set_tests_properties(tools_sil.${bus} PROPERTIES LABELS vcan TIMEOUT 1800)
      add_dependencies(vcan-tests divepilot divepilot-sim)
      if(_DIVEPILOT_VCAN_LOCK)
        set_tests_properties(tools_sil.${bus} PROPERTIES RESOURCE_LOCK ${_DIVEPILOT_VCAN_LOCK})
      endif()
    else()
      set_tests_properties(tools_sil.${bus} PROPERTIES LABELS integration TIMEOUT 600)
    endif()
  endforeach()
endif()

# tools/campaign on a 2-scenario x 2-law x 2-seed grid (60 s of each), with this build's binaries.
if(TARGET divepilot AND TARGET divepilot-sim)
  add_test(NAME tools.campaign.memory
    COMMAND "${DIVEPILOT_DEBIAN_PYTHON_SIL}" "${CMAKE_CURRENT_SOURCE_DIR}/campaign_command_test.py" "${CMAKE_BINARY_DIR}")
  set_tests_properties(tools.campaign.memory PROPERTIES LABELS integration TIMEOUT 1800)
endif()

# The fault campaign (tools/fault-campaign: every sil/scenarios/faults file on the memory bus, each
# checked against its [expect]) with this build's binaries; it fails if any scenario does.
if(TARGET divepilot AND TARGET divepilot-sim)
  add_test(NAME tools.fault_campaign.memory
    COMMAND "${CMAKE_SOURCE_DIR}/tools/fault-campaign" --bus memory --build-dir "${CMAKE_BINARY_DIR}"
            --out "${CMAKE_CURRENT_BINARY_DIR}/fault-campaign")
  set_tests_properties(tools.fault_campaign.memory PROPERTIES LABELS integration TIMEOUT 900)
endif()
