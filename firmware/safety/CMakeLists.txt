target_sources(divepilot_firmware PRIVATE
  fault_latch.cpp
  signal_monitor.cpp
)
