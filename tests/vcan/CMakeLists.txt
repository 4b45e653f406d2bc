# SocketCAN back end against the real kernel (vcan0), through tools/with-vcan (UML where the host
# kernel has no CAN); never under ASan. One guest boot per TEST_GROUP.
divepilot_add_cpputest(test_hal_vcan
  SOURCES socketcan_vcan_test.cpp
  LIBRARIES divepilot_hal_socketcan divepilot_hal_posix divepilot_hal
  LABELS vcan
  WRAPPER ${DIVEPILOT_WITH_VCAN} --iface vcan0 --timeout 240 --
  PER_GROUP
  TIMEOUT 300)

# The divepilot binary in lockstep over vcan0 against a scripted responder thread; candump checks
# the bus. One guest boot for the group.
divepilot_add_cpputest(test_divepilot_vcan
  SOURCES divepilot_vcan_test.cpp
  LIBRARIES divepilot_hal_socketcan divepilot_hal_posix divepilot_hal
  LABELS vcan
  WRAPPER ${DIVEPILOT_WITH_VCAN} --iface vcan0 --timeout 240 --
  PER_GROUP
  TIMEOUT 300)
target_include_directories(test_divepilot_vcan PRIVATE "${CMAKE_SOURCE_DIR}/tests/unit/app")
target_compile_definitions(test_divepilot_vcan PRIVATE DIVEPILOT_BINARY="$<TARGET_FILE:divepilot>")
add_dependencies(test_divepilot_vcan divepilot)
