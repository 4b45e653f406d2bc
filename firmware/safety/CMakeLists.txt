target_sources(divepilot_firmware PRIVATE
  failsafe_policy.cpp
  fault_latch.cpp
  health_monitor.cpp
  jump_gate.cpp
  signal_monitor.cpp
)
