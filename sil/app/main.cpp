// divepilot-sim: the SIL's simulated vehicle. main() only parses the command line and dispatches
// to a mode; each mode lives in its own file (open_loop_mode.cpp today; the CAN device emulator
// mode will be added beside it).

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "open_loop_mode.hpp"

int main(int argc, char** argv) {
  CLI::App cli{"divepilot-sim: simulated AUV (vehicle, actuators, environment, sensors) driven by a scenario file"};
  std::string scenario;
  bool open_loop = false;
  divepilot::sil::app::OpenLoopOptions open_loop_options;
  cli.add_option("--scenario", scenario, "scenario file (TOML)")->required()->check(CLI::ExistingFile);
  cli.add_flag("--open-loop", open_loop,
               "fly with fixed commands (--plane, --rpm), no autopilot; write a CSV time history to --out");
  divepilot::sil::app::add_open_loop_options(cli, open_loop_options);
  cli.footer("Modes: --open-loop is the only mode implemented so far. Exit status: 0 ok, 1 I/O error, 2 bad input.");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    return rc == 0 ? 0 : 2;
  }
  if (open_loop) return divepilot::sil::app::run_open_loop_mode(scenario, open_loop_options);
  std::cerr << "divepilot-sim: no mode given; use --open-loop (see --help)\n";
  return 2;
}
