# One driver per device kind, on top of the CAN message set; part of divepilot_hal (flies).
target_sources(divepilot_hal PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src/autopilot_devices.cpp")
target_include_directories(divepilot_hal PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
