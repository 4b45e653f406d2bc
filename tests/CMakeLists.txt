# CppUTest suites, registered one CTest entry per test with labels:
#   unit         pure computation, fast, also run under qemu for the aarch64 build
#   integration  several components or processes on the host
#   vcan         needs virtual CAN: run through tools/with-vcan (never under ASan, see README)
add_library(divepilot_test_main STATIC support/cpputest_main.cpp support/run_command.cpp)
target_link_libraries(divepilot_test_main PUBLIC CppUTest CppUTestExt)
target_include_directories(divepilot_test_main PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/support")
divepilot_warnings(divepilot_test_main)

# No test reads anything outside the repository: a user's clone has nothing beside it. Reference
# values a test compares with are copied into the test, with their source.
set(DIVEPILOT_WITH_VCAN "${CMAKE_SOURCE_DIR}/tools/with-vcan")

add_subdirectory(unit)
if(DIVEPILOT_HOST_TOOLS)
  add_subdirectory(integration)
  add_subdirectory(vcan)
  add_subdirectory(tools)
endif()
