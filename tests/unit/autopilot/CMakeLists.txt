divepilot_add_cpputest(test_autopilot
  SOURCES
    autopilot_test.cpp
    mode_manager_test.cpp
    failsafe_policy_test.cpp
    autopilot_failsafe_test.cpp
    law_table_test.cpp
    speed_guidance_test.cpp
  LIBRARIES divepilot_firmware
  LABELS unit)
