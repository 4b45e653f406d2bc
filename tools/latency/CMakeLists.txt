# divepilot-latency: SYNC-to-command latency of divepilot on a CAN interface (host only; run from a
# Release build inside tools/with-vcan, see the file's header).
add_executable(divepilot-latency divepilot_latency.cpp)
target_link_libraries(divepilot-latency PRIVATE divepilot_hal_posix divepilot_hal divepilot_cli_checks CLI11::CLI11)
divepilot_warnings(divepilot-latency)
divepilot_bad_input_tests(latency_cli divepilot-latency unit
    "UnknownOption|--bogus"
    "NegativeSamples|--samples;-5"
    "ZeroSamples|--samples;0"
    "NegativeWarmup|--warmup;-1"
    "NaNTimeout|--timeout;nan"
    "InfiniteReadyTimeout|--ready-timeout;inf")
divepilot_version_test(divepilot-latency)
