target_sources(divepilot_firmware PRIVATE
  autopilot.cpp
  mode_manager.cpp
  observer_bank.cpp
)
