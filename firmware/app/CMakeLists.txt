# firmware/app: main() of the flight binary and its wiring to the OS (real-time scheduling,
# signals, the logging thread, files). Unlike the rest of firmware/, this code may do I/O and
# throw at start-up; the per-cycle paths it calls stay allocation-free and lock-free.
foreach(part config)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()

# The command-line checks every binary shares (cli_checks.hpp: header only, on CLI11).
add_library(divepilot_cli_checks INTERFACE)
target_include_directories(divepilot_cli_checks INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(divepilot_cli_checks INTERFACE CLI11::CLI11 divepilot_version)

add_library(divepilot_app_support STATIC
  realtime.cpp
  shutdown_signal.cpp
)
target_include_directories(divepilot_app_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(divepilot_app_support PUBLIC Threads::Threads)
divepilot_warnings(divepilot_app_support FLIGHT)

# The cycle against any CanPort + Clock (vehicle, SIL over vcan, single-process SIL on the memory
# bus): flight code, with the strict warnings; every cycle function is noexcept. (Not built with
# -fno-exceptions: the HAL driver headers it includes use a consteval `throw` as their compile-time
# error for a misspelt signal name, which GCC rejects under -fno-exceptions even unevaluated.)
# csv_log is the logging thread's formatter, kept here so every user of the ring writes the same
# firmware.csv.
add_library(divepilot_flight STATIC
  flight_cycle.cpp
  flight_loop.cpp
  input_mapping.cpp
  output_frames.cpp
  health_report.cpp
  emcy_scheduler.cpp
  csv_log.cpp
  event_log.cpp
)
target_include_directories(divepilot_flight PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(divepilot_flight PUBLIC divepilot_firmware divepilot_hal Threads::Threads)
divepilot_warnings(divepilot_flight FLIGHT)

# Start-up configuration of the binary: the [app] table and the seam to the control-law loader.
add_library(divepilot_app_settings STATIC
  app_settings.cpp
  core_config.cpp
)
target_include_directories(divepilot_app_settings PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(divepilot_app_settings PUBLIC divepilot_firmware divepilot_config divepilot_hal tomlplusplus::tomlplusplus)
divepilot_warnings(divepilot_app_settings)

add_executable(divepilot main.cpp)
target_link_libraries(divepilot PRIVATE divepilot_cli_checks
  divepilot_flight divepilot_app_settings divepilot_app_support
  divepilot_hal_socketcan divepilot_hal_posix divepilot_hal_memory CLI11::CLI11)
divepilot_warnings(divepilot)
divepilot_version_test(divepilot)
