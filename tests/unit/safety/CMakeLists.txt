divepilot_add_cpputest(test_safety
  SOURCES
    fault_latch_test.cpp
    signal_monitor_test.cpp
  LIBRARIES divepilot_firmware
  LABELS unit)
