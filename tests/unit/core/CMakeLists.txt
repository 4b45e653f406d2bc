divepilot_add_cpputest(test_core
  SOURCES
    saturation_test.cpp
  LIBRARIES divepilot_firmware
  LABELS unit)
