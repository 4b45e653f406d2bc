# SocketCAN back end against the real kernel (vcan0), through tools/with-vcan (UML where the host
# kernel has no CAN); never under ASan. One guest boot per TEST_GROUP.
divepilot_add_cpputest(test_hal_vcan
  SOURCES socketcan_vcan_test.cpp
  LIBRARIES divepilot_hal_socketcan divepilot_hal_posix divepilot_hal
  LABELS vcan
  WRAPPER ${DIVEPILOT_WITH_VCAN} --iface vcan0 --timeout 240 --
  PER_GROUP
  TIMEOUT 300)
