divepilot_add_cpputest(test_autopilot
  SOURCES
    autopilot_test.cpp
  LIBRARIES divepilot_firmware
  LABELS unit)
