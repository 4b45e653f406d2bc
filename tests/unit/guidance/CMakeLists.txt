divepilot_add_cpputest(test_guidance
  SOURCES
    command_generator_test.cpp
    mission_test.cpp
  LIBRARIES divepilot_firmware
  LABELS unit)
