# divepilot-sim: the SIL's vehicle and devices. For now one mode, --open-loop (fixed commands,
# CSV out); the device emulators on CAN are another mode of the same executable (see main.cpp).
add_library(divepilot_sim_app STATIC open_loop_mode.cpp)
target_include_directories(divepilot_sim_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(divepilot_sim_app PUBLIC divepilot_sim_physics CLI11::CLI11)
divepilot_warnings(divepilot_sim_app)

add_executable(divepilot-sim main.cpp)
target_link_libraries(divepilot-sim PRIVATE divepilot_sim_app)
divepilot_warnings(divepilot-sim)
