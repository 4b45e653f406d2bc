target_sources(divepilot_firmware PRIVATE
  command_generator.cpp
  mission.cpp
)
