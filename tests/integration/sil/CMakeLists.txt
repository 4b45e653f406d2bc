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
endif()
