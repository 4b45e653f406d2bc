target_sources(divepilot_firmware PRIVATE
  smc/sliding_mode_design.cpp
  smc/sliding_mode_controller.cpp
  smc/smc_law.cpp
  observer/luenberger_observer.cpp
  observer/full_order_observer.cpp
  adaptive_smc/adaptive_sliding_mode.cpp
  adaptive_smc/adaptive_smc_law.cpp
  self_tuning/self_tuning_smc.cpp
  self_tuning/self_tuning_law.cpp
  actuator_model/stern_plane_servo.cpp
  actuator_model/thruster_shaft.cpp
  pid_cascade/pid.cpp
  pid_cascade/pid_cascade.cpp
  pid_cascade/pid_cascade_law.cpp
)
