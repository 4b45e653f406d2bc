target_sources(divepilot_firmware PRIVATE
  autopilot.cpp
  control_law.cpp
  mode_manager.cpp
  observer_bank.cpp
)
