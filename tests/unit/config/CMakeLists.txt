divepilot_add_cpputest(test_config
  SOURCES
    autopilot_config_test.cpp
    autopilot_config_base_test.cpp
    toml_reader_test.cpp
    law_section_reader_test.cpp
  LIBRARIES divepilot_config
  LABELS unit)
target_compile_definitions(test_config PRIVATE
  DIVEPILOT_EXAMPLE_CONFIG="${CMAKE_SOURCE_DIR}/firmware/app/config/example_autopilot.toml")
