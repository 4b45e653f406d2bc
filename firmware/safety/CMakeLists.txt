target_sources(divepilot_firmware PRIVATE
  fault_latch.cpp
  health_monitor.cpp
  jump_gate.cpp
  signal_monitor.cpp
)
