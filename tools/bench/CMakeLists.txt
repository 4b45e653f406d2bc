# divepilot-bench: cycle-time benchmark of the control laws, the whole core (Autopilot::step) and
# the whole cycle (FlightCycle on the memory bus); host only, run it from a Release build.
add_executable(divepilot-bench divepilot_bench.cpp)
target_link_libraries(divepilot-bench PRIVATE divepilot_flight divepilot_hal_memory divepilot_firmware CLI11::CLI11)
divepilot_warnings(divepilot-bench)
