divepilot_add_cpputest(test_model
  SOURCES
    arx_model_test.cpp
  LIBRARIES divepilot_firmware
  LABELS unit)
