# divepilot-sim: the SIL's vehicle and devices. Modes: on a SocketCAN bus facing the divepilot binary
# (can_mode, default), single process on the memory bus with the autopilot's FlightCycle
# (memory_mode, when firmware/app's divepilot_flight exists), and --open-loop (see main.cpp).
add_library(divepilot_sim_app STATIC
  open_loop_mode.cpp
  can_mode.cpp
  start_wait.cpp
  sim_session.cpp
  progress_line.cpp
  pressure_feed.cpp)
target_include_directories(divepilot_sim_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(divepilot_sim_app PUBLIC
  divepilot_sim_physics divepilot_sim_devices divepilot_hal_socketcan divepilot_hal_posix divepilot_hal_memory
  divepilot_cli_checks CLI11::CLI11)
if(TARGET divepilot_flight AND TARGET divepilot_app_settings)
  target_sources(divepilot_sim_app PRIVATE memory_mode.cpp)
  target_link_libraries(divepilot_sim_app PUBLIC divepilot_flight divepilot_app_settings)
else()
  message(STATUS "sil/app: no divepilot_flight library: divepilot-sim --bus memory is not available")
  target_sources(divepilot_sim_app PRIVATE memory_mode_unavailable.cpp)
endif()
divepilot_warnings(divepilot_sim_app)

add_executable(divepilot-sim main.cpp)
target_link_libraries(divepilot-sim PRIVATE divepilot_sim_app)
divepilot_warnings(divepilot-sim)
divepilot_bad_input_tests(sim_cli divepilot-sim unit
    "NaNDuration|--scenario;${CMAKE_SOURCE_DIR}/sil/scenarios/default.toml;--duration;nan"
    "NegativeDuration|--scenario;${CMAKE_SOURCE_DIR}/sil/scenarios/default.toml;--duration;-1"
    "NegativeSeed|--scenario;${CMAKE_SOURCE_DIR}/sil/scenarios/default.toml;--seed;-5"
    "HexSeed|--scenario;${CMAKE_SOURCE_DIR}/sil/scenarios/default.toml;--seed;0x10"
    "InfiniteCommandWait|--scenario;${CMAKE_SOURCE_DIR}/sil/scenarios/default.toml;--command-wait;inf"
    "NaNPlane|--scenario;${CMAKE_SOURCE_DIR}/sil/scenarios/default.toml;--open-loop;--plane;nan")
divepilot_version_test(divepilot-sim)
