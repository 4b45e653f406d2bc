divepilot_add_cpputest(test_app_support
  SOURCES
    spsc_ring_test.cpp
  LIBRARIES divepilot_app_support
  LABELS unit)

# The cycle on the memory bus (single thread), its mapping, the CSV format and the [app] loader.
divepilot_add_cpputest(test_app_flight
  SOURCES
    flight_cycle_test.cpp
    flight_safety_test.cpp
    safety_reports_test.cpp
    output_frames_test.cpp
    csv_log_test.cpp
    app_settings_test.cpp
  LIBRARIES divepilot_flight divepilot_app_settings divepilot_hal_memory
  LABELS unit)

# 10^4 cycles, zero allocations. A binary of its own: the malloc-level counter of
# tests/unit/alloc (when present) replaces malloc for the whole executable.
divepilot_add_cpputest(test_app_allocation
  SOURCES flight_allocation_test.cpp
  LIBRARIES divepilot_flight divepilot_hal_memory
  LABELS unit)
set(_malloc_counter "${CMAKE_CURRENT_SOURCE_DIR}/../alloc/allocation_counter.cpp")
if(EXISTS "${_malloc_counter}")
  target_sources(test_app_allocation PRIVATE "${_malloc_counter}")
  target_include_directories(test_app_allocation PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../alloc")
  target_compile_definitions(test_app_allocation PRIVATE DIVEPILOT_HAVE_MALLOC_COUNTER)
endif()

# Tests that start threads. Not in the aarch64 cross build: Debian 12's qemu-aarch64 (7.2) hangs
# in the first pthread_create of a dynamically linked guest (statically linked ones run), so
# these run natively only; the code under test is portable std::thread/std::atomic code.
if(NOT CMAKE_CROSSCOMPILING)
  divepilot_add_cpputest(test_app_threads
    SOURCES
      spsc_ring_threads_test.cpp
      log_writer_test.cpp
      flight_log_thread_test.cpp
    LIBRARIES divepilot_app_support divepilot_flight divepilot_hal_memory
    LABELS unit)
endif()
