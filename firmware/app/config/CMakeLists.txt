# TOML configuration loading: a library of its own so the flight binary (app/) and the host tools
# (tools/design) read the same file the same way. Start-up code: exceptions allowed (toml++).
add_library(divepilot_config STATIC autopilot_config.cpp)
target_link_libraries(divepilot_config PUBLIC divepilot_firmware tomlplusplus::tomlplusplus)
divepilot_warnings(divepilot_config)
