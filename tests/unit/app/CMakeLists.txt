divepilot_add_cpputest(test_app_support
  SOURCES
    spsc_ring_test.cpp
  LIBRARIES divepilot_app_support
  LABELS unit)

# Tests that start threads. Not in the aarch64 cross build: Debian 12's qemu-aarch64 (7.2) hangs
# in the first pthread_create of a dynamically linked guest (statically linked ones run), so
# these run natively only; the code under test is portable std::thread/std::atomic code.
if(NOT CMAKE_CROSSCOMPILING)
  divepilot_add_cpputest(test_app_threads
    SOURCES
      spsc_ring_threads_test.cpp
      log_writer_test.cpp
    LIBRARIES divepilot_app_support
    LABELS unit)
endif()
