# divepilot_sim_physics: the simulated world (vehicle models, actuators, environment, sensors,
# integrator, scenario loading). Host only; includes are "physics/<file>.hpp".
add_library(divepilot_sim_physics STATIC
  linear_vehicle.cpp
  current.cpp
  fault_loader.cpp
  actuator_faults.cpp
  linearise.cpp
  open_loop.cpp
  scenario_document.cpp
  scenario_json.cpp
  scenario_loader.cpp
  simulation.cpp
  stern_plane_servo.cpp
  thruster.cpp
  remus100_vehicle.cpp
  seabed.cpp
  sensor_channel.cpp
  truth_csv.cpp
  vehicle_file.cpp
  vehicle_model.cpp
  waves.cpp
)
target_include_directories(divepilot_sim_physics PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
# The [expect] table names faults by the firmware's catalogue (header-only: cycle/fault_id.hpp).
target_include_directories(divepilot_sim_physics PRIVATE "${PROJECT_SOURCE_DIR}/firmware")
target_link_libraries(divepilot_sim_physics PUBLIC Eigen3::Eigen divepilot_toml_reader)
# The scenario's [autopilot] law is checked against the firmware's law table.
target_link_libraries(divepilot_sim_physics PUBLIC divepilot_firmware)
divepilot_warnings(divepilot_sim_physics)
# The wave strip integral is complex arithmetic in the inner loop; without this GCC calls
# __muldc3 for every complex product (to rescue inf·0 cases that cannot occur with finite wave
# data), which was half the cost of a 30-component wave step.
set_source_files_properties(waves.cpp PROPERTIES COMPILE_OPTIONS "-fcx-limited-range")
