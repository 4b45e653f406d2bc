# Unit tests of the simulated world (sil/physics): physics figures a reader can check by hand.
divepilot_add_cpputest(test_sil_physics
  SOURCES
    remus100_trim_test.cpp
    remus100_hydrostatics_test.cpp
    remus100_energy_test.cpp
    remus100_current_test.cpp
    linearise_test.cpp
    full_order_observer_test.cpp
    output_redefinition_remus_test.cpp
    actuators_test.cpp
    scenario_loader_test.cpp
    fault_loader_test.cpp
    expect_loader_test.cpp
    scenario_json_test.cpp
    scenario_base_test.cpp
    actuator_faults_test.cpp
    linear_vehicle_test.cpp
    sensors_test.cpp
    seabed_test.cpp
    current_test.cpp
    waves_test.cpp
    open_loop_test.cpp
    open_loop_mode_test.cpp
    simulation_allocation_test.cpp
  LIBRARIES divepilot_sim_physics divepilot_sim_app
  LABELS unit)
target_compile_definitions(test_sil_physics PRIVATE
  DIVEPILOT_SIL_DIR="${CMAKE_SOURCE_DIR}/sil")

# The device emulators of divepilot-sim (sil/devices) against a scripted autopilot on the memory bus
# (and the autopilot's health monitor, for the altitude it makes of the simulated sounder ahead).
divepilot_add_cpputest(test_sil_devices
  SOURCES
    device_emulator_test.cpp
    device_readings_test.cpp
    mission_player_test.cpp
    bus_faults_test.cpp
    emulator_allocation_test.cpp
    realtime_emulator_test.cpp
  LIBRARIES divepilot_sim_devices divepilot_hal_memory divepilot_hal_posix divepilot_firmware
  LABELS unit)
target_compile_definitions(test_sil_devices PRIVATE
  DIVEPILOT_SIL_DIR="${CMAKE_SOURCE_DIR}/sil")
