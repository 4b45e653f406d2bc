# The divepilot binary as a process: command line and configuration errors (no CAN needed).
divepilot_add_cpputest(test_divepilot_cli
  SOURCES divepilot_cli_test.cpp
  LABELS integration)
target_compile_definitions(test_divepilot_cli PRIVATE DIVEPILOT_BINARY="$<TARGET_FILE:divepilot>")
add_dependencies(test_divepilot_cli divepilot)
set(_example "${CMAKE_SOURCE_DIR}/firmware/app/config/example_autopilot.toml")
divepilot_bad_input_tests(divepilot_cli divepilot integration
    "UnknownOption|--config;${_example};--bogus"
    "NaNDuration|--config;${_example};--duration;nan"
    "InfiniteDuration|--config;${_example};--duration;inf"
    "NegativeCycles|--config;${_example};--cycles;-5"
    "TextCycles|--config;${_example};--cycles;many"
    "UnknownLaw|--config;${_example};--law;lqr")
