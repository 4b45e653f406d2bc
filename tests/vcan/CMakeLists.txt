# Timeouts are hang guards sized for a loaded 2-core machine, not timing claims.
# SocketCAN back end against the real kernel (vcan0), through tools/with-vcan (UML where the host
# kernel has no CAN); never under ASan. One guest boot per TEST_GROUP.
divepilot_add_cpputest(test_hal_vcan
  SOURCES socketcan_vcan_test.cpp
  LIBRARIES divepilot_hal_socketcan divepilot_hal_posix divepilot_hal
  LABELS vcan
  WRAPPER ${DIVEPILOT_WITH_VCAN} --iface vcan0 --timeout 900 --
  PER_GROUP
  TIMEOUT 1000)

# The divepilot binary in lockstep over vcan0 against a scripted responder thread; candump checks
# the bus; divepilot-latency starting divepilot on its readiness notification. One guest boot per
# group.
divepilot_add_cpputest(test_divepilot_vcan
  SOURCES divepilot_vcan_test.cpp
  LIBRARIES divepilot_hal_socketcan divepilot_hal_posix divepilot_hal
  LABELS vcan
  WRAPPER ${DIVEPILOT_WITH_VCAN} --iface vcan0 --timeout 900 --
  PER_GROUP
  TIMEOUT 1000)
target_include_directories(test_divepilot_vcan PRIVATE "${CMAKE_SOURCE_DIR}/tests/unit/app")
target_compile_definitions(test_divepilot_vcan PRIVATE DIVEPILOT_BINARY="$<TARGET_FILE:divepilot>"
  DIVEPILOT_LATENCY_BINARY="$<TARGET_FILE:divepilot-latency>")
add_dependencies(test_divepilot_vcan divepilot divepilot-latency)

# The closed-loop SIL over vcan: divepilot-sim and the divepilot binary as two processes in lockstep,
# started by the SIL harness (tools/lib/sil-guest) on their readiness notifications; the memory-bus
# determinism check, candump rates and the python-can pressure-sensor peer. Needs the flight binary
# (firmware/app). One guest boot per TEST_GROUP.
if(TARGET divepilot AND TARGET divepilot-sim)
  divepilot_add_cpputest(test_sil_vcan
    SOURCES sil_closed_loop_vcan_test.cpp
    LABELS vcan
    WRAPPER ${DIVEPILOT_WITH_VCAN} --iface vcan0 --timeout 1500 --
    PER_GROUP
    TIMEOUT 1600)
  target_include_directories(test_sil_vcan PRIVATE "${CMAKE_SOURCE_DIR}/tests/integration/sil")
  target_compile_definitions(test_sil_vcan PRIVATE
    DIVEPILOT_SIM_BIN="$<TARGET_FILE:divepilot-sim>"
    DIVEPILOT_BIN="$<TARGET_FILE:divepilot>"
    DIVEPILOT_SIL_DIR="${CMAKE_SOURCE_DIR}/sil"
    DIVEPILOT_SIL_GUEST="${CMAKE_SOURCE_DIR}/tools/lib/sil-guest")
  add_dependencies(test_sil_vcan divepilot divepilot-sim)
endif()
