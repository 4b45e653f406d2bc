divepilot_add_cpputest(test_hal
  SOURCES
    crc8_test.cpp
    alive_counter_test.cpp
    signal_codec_test.cpp
    message_codec_test.cpp
    bus_load_test.cpp
    drivers_test.cpp
    node_monitor_test.cpp
    autopilot_reports_test.cpp
    memory_bus_test.cpp
    dbc_test.cpp
    socketcan_open_test.cpp
    cycle_allocation_test.cpp
    service_notify_test.cpp
  LIBRARIES divepilot_hal divepilot_hal_dbc divepilot_hal_memory divepilot_hal_posix divepilot_hal_socketcan
  LABELS unit)
# Tests that start a thread or fork a child run natively only: under qemu-aarch64 7.2 (Debian 12)
# on our build machines both hang (even a bare std::thread, or fork() then _exit()), so the aarch64
# preset leaves them out.
if(NOT CMAKE_CROSSCOMPILING)
  target_sources(test_hal PRIVATE memory_bus_thread_test.cpp service_notify_child_test.cpp)
endif()
target_compile_definitions(test_hal PRIVATE DIVEPILOT_DBC_FILE="${CMAKE_SOURCE_DIR}/tools/can/divepilot.dbc")
