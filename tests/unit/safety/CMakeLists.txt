divepilot_add_cpputest(test_safety
  SOURCES
    fault_latch_test.cpp
    signal_monitor_test.cpp
    jump_gate_test.cpp
    health_monitor_test.cpp
    health_monitor_links_test.cpp
    health_monitor_speed_test.cpp
    health_monitor_nominal_test.cpp
  LIBRARIES divepilot_firmware
  LABELS unit)

# The health monitor's allocation-free proof. A binary of its own: the malloc-level counter of
# tests/unit/alloc replaces malloc for the whole executable (as test_app_allocation does).
set(_malloc_counter "${CMAKE_CURRENT_SOURCE_DIR}/../alloc/allocation_counter.cpp")
if(EXISTS "${_malloc_counter}")
  divepilot_add_cpputest(test_safety_allocation
    SOURCES health_monitor_allocation_test.cpp "${_malloc_counter}"
    LIBRARIES divepilot_firmware
    LABELS unit)
  target_include_directories(test_safety_allocation PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../alloc")
endif()
