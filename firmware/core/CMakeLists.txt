target_sources(divepilot_firmware PRIVATE
  saturation.cpp
  rate_limiter.cpp
  low_pass.cpp
  riccati.cpp
)
