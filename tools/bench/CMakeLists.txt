# divepilot-bench: cycle-time benchmark of the control laws, the whole core (Autopilot::step) and
# the whole cycle (FlightCycle on the memory bus); host only, run it from a Release build.
add_executable(divepilot-bench divepilot_bench.cpp)
target_link_libraries(divepilot-bench PRIVATE divepilot_flight divepilot_hal_memory divepilot_firmware divepilot_cli_checks CLI11::CLI11)
divepilot_warnings(divepilot-bench)

# Command-line checks (they run the program, never assert on a figure): a tiny run prints every
# row and writes the JSON; bad input exits 2 with one line on stderr.
set(DIVEPILOT_BENCH_ROWS
  smc observer adaptive_smc rls_update self_tuning_smc pipeline.decimation_25 pipeline.decimation_1
  autopilot.smc autopilot.adaptive_smc autopilot.self_tuning_smc autopilot.pid_cascade autopilot.sosm_rhnn
  autopilot.csmc
  flight_cycle.smc flight_cycle.self_tuning_smc flight_cycle.devices)
add_test(NAME bench_cli.TinyRunPrintsEveryRow
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:divepilot-bench>
    "-DARGS=--batches;3;--batch-size;20;--warmup;50" "-DROWS=${DIVEPILOT_BENCH_ROWS}"
    -DJSON=${CMAKE_CURRENT_BINARY_DIR}/bench_cli_tiny.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_every_row.cmake)
set_tests_properties(bench_cli.TinyRunPrintsEveryRow PROPERTIES LABELS integration TIMEOUT 300)
divepilot_bad_input_tests(bench_cli divepilot-bench integration
    "NegativeBatches|--batches;-5"
    "ZeroBatchSize|--batch-size;0"
    "BatchSizeAboveLogRing|--batch-size;4097"
    "NaNWarmup|--warmup;nan"
    "NotANumber|--batches;ten"
    "FractionalBatches|--batches;2.5"
    "MissingValue|--batches"
    "UnknownCase|--case;no_such_case"
    "RemovedStepsOption|--steps;1000000"
    "UnwritableJson|--json;/nonexistent-dir/bench.json")
divepilot_version_test(divepilot-bench)
