# Simulator benchmark (Google Benchmark, libbenchmark-dev): cost per control step and real-time
# factor. Not a test: run it from a Release build, e.g.
#   build/h-sil-rel/sil/bench/divepilot-sim-bench
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "sil/bench: Google Benchmark not found (libbenchmark-dev); divepilot-sim-bench not built")
  return()
endif()
add_executable(divepilot-sim-bench sim_step_bench.cpp)
target_link_libraries(divepilot-sim-bench PRIVATE divepilot_sim_physics benchmark::benchmark)
target_compile_definitions(divepilot-sim-bench PRIVATE
  DIVEPILOT_SIL_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../scenarios")
divepilot_warnings(divepilot-sim-bench)
