# divepilot-bench: cycle-time benchmark of the control laws (host only; run from a Release build).
add_executable(divepilot-bench divepilot_bench.cpp)
target_link_libraries(divepilot-bench PRIVATE divepilot_firmware CLI11::CLI11)
divepilot_warnings(divepilot-bench)
