# The entry scripts of tools/: the package list of the bootstrap and the virtual-CAN runner.
divepilot_add_cpputest(test_bootstrap
  SOURCES bootstrap_test.cpp
  LABELS integration)
target_compile_definitions(test_bootstrap PRIVATE DIVEPILOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The runner's own tests boot their guests themselves (no WRAPPER); label vcan keeps them out of
# the asan build, whose tests must not need virtual CAN.
divepilot_add_cpputest(test_with_vcan
  SOURCES with_vcan_test.cpp
  LABELS vcan
  TIMEOUT 180)
target_compile_definitions(test_with_vcan PRIVATE DIVEPILOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
