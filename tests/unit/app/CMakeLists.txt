divepilot_add_cpputest(test_app_support
  SOURCES
    spsc_ring_test.cpp
    log_writer_test.cpp
  LIBRARIES divepilot_app_support
  LABELS unit)
