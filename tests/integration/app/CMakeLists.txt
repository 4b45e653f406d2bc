# The divepilot binary as a process: command line and configuration errors (no CAN needed).
divepilot_add_cpputest(test_divepilot_cli
  SOURCES divepilot_cli_test.cpp
  LABELS integration)
target_compile_definitions(test_divepilot_cli PRIVATE DIVEPILOT_BINARY="$<TARGET_FILE:divepilot>")
add_dependencies(test_divepilot_cli divepilot)
