# divepilot_sim_devices: the device emulators of divepilot-sim. The simulated vehicle answers on the
# CAN bus as every device node (pressure sensor, attitude sensor, stern-plane servo, thruster, both
# echo sounders, speed log, mission computer), through hal's device-side senders and command receivers, so the
# SIL exercises the same codecs, counters and CRCs as the vehicle. Host only; includes are
# "devices/<file>.hpp". Everything per cycle is allocation-free after construction.
add_library(divepilot_sim_devices STATIC
  device_readings.cpp
  bus_devices.cpp
  bus_faults.cpp
  actuator_commands.cpp
  mission_player.cpp
  emulated_devices.cpp
  lockstep_emulator.cpp
  realtime_emulator.cpp
)
target_include_directories(divepilot_sim_devices PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(divepilot_sim_devices PUBLIC divepilot_sim_physics divepilot_hal)
divepilot_warnings(divepilot_sim_devices)
