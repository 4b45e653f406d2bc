#pragma once
// The --open-loop mode of divepilot-sim: fly a scenario with fixed plane and rpm commands and
// write <out>/open_loop.csv.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace divepilot::sil::app {

struct OpenLoopOptions {
  double plane_rad = 0.0;
  double rpm = 0.0;
  std::string out_dir;
  std::optional<double> duration_s;  // overrides the scenario's
};

// Adds --plane and --rpm to the command line (--out and --duration are main()'s, shared by all modes).
void add_open_loop_options(CLI::App& cli, OpenLoopOptions& o);

// Returns the process exit status: 0 ok, 2 bad input (scenario, options), 1 I/O failure.
int run_open_loop_mode(const std::string& scenario_file, const OpenLoopOptions& o);

}  // namespace divepilot::sil::app
