# POSIX clock for the vehicle and real-time SIL runs, and the service manager's readiness
# notification (flies: builds for aarch64).
add_library(divepilot_hal_posix STATIC src/monotonic_clock.cpp src/service_notify.cpp)
target_include_directories(divepilot_hal_posix PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(divepilot_hal_posix PUBLIC divepilot_hal)
divepilot_warnings(divepilot_hal_posix FLIGHT)
