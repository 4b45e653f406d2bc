divepilot_add_cpputest(test_core
  SOURCES
    saturation_test.cpp
    pole_placement_test.cpp
    left_null_vector_test.cpp
    matrix_exponential_test.cpp
    filters_test.cpp
    rls_test.cpp
    riccati_test.cpp
  LIBRARIES divepilot_firmware
  LABELS unit)
