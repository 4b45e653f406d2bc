divepilot_add_cpputest(test_control
  SOURCES
    sliding_mode_design_test.cpp
    luenberger_observer_test.cpp
    closed_loop_smc_test.cpp
    identification_test.cpp
    adaptive_smc_test.cpp
    closed_loop_adaptive_test.cpp
    actuator_model_test.cpp
    pid_cascade_test.cpp
    sosm_test.cpp
    output_redefinition_test.cpp
    inverse_servo_test.cpp
    integral_smc_test.cpp
    wave_frequency_test.cpp
    pitch_hold_test.cpp
    redefined_output_law_test.cpp
    depth_only_kalman_test.cpp
    smc_reference_feedforward_test.cpp
    smc_integral_test.cpp
    speed_loop_test.cpp
  LIBRARIES divepilot_firmware
  LABELS unit)
