target_sources(divepilot_firmware PRIVATE
  autopilot.cpp
)
