target_sources(divepilot_firmware PRIVATE
  dive_plane_model.cpp
  arx_model.cpp
)
