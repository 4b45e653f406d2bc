# Linux SocketCAN back end (CAN_RAW). Flies on the vehicle: builds for the aarch64 preset.
add_library(divepilot_hal_socketcan STATIC src/socketcan_port.cpp)
target_include_directories(divepilot_hal_socketcan PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(divepilot_hal_socketcan PUBLIC divepilot_hal)
divepilot_warnings(divepilot_hal_socketcan FLIGHT)
