target_sources(divepilot_firmware PRIVATE
  saturation.cpp
)
