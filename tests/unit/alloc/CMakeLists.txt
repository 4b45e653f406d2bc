# Allocation-free proof of the per-cycle code (see allocation_counter.hpp for how it counts).
divepilot_add_cpputest(test_alloc
  SOURCES
    allocation_free_test.cpp
    autopilot_allocation_test.cpp
    allocation_counter.cpp
  LIBRARIES divepilot_firmware
  LABELS unit)
# Eigen's own run-time check (eigen_assert on any heap use while disallowed; active in Debug).
target_compile_definitions(test_alloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
