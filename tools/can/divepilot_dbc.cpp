// divepilot-dbc: export the CAN message table (hal/can/message_set.hpp) as a DBC file, check the
// committed one, and print the worst-case bus load computed from the same table.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli_checks.hpp"
#include "divepilot/hal/can/dbc_writer.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Export the divepilot CAN message set as DBC and report the bus load"};
  std::string out_path;
  std::string check_path;
  double bitrate = 500'000.0;
  double cycle_hz = 50.0;
  app.add_option("--out", out_path, "Write the DBC to FILE")->option_text("FILE");
  app.add_option("--check", check_path, "Exit 1 if FILE differs from the export")->option_text("FILE");
  // Classic CAN runs 10 kbit/s .. 1 Mbit/s; the autopilot's cycle 1 .. 1000 Hz.
  app.add_option("--bitrate", bitrate, "Bus bit rate for the load figure [bit/s], 10000 .. 1000000")
      ->check(divepilot::app::cli::finite_range(10'000.0, 1'000'000.0));
  app.add_option("--cycle-hz", cycle_hz, "Autopilot cycle rate (SYNC rate) [Hz], 1 .. 1000")
      ->check(divepilot::app::cli::finite_range(1.0, 1000.0));
  app.footer("Exit status: 0 done (--check: the file matches); 1 --check: the file differs; 2 bad usage or a file\n"
             "that cannot be read or written.");
  divepilot::app::cli::add_version_flag(app, "divepilot-dbc");
  if (const auto done = divepilot::app::cli::parse(app, argc, argv, "divepilot-dbc")) return *done;

  const std::string dbc = divepilot::hal::can::dbc_text(cycle_hz);
  int status = 0;
  if (!out_path.empty()) {
    std::ofstream out{out_path, std::ios::binary | std::ios::trunc};
    out << dbc;
    if (!out.good()) {
      std::fprintf(stderr, "divepilot-dbc: cannot write %s\n", out_path.c_str());
      return 2;
    }
    std::printf("wrote %s\n", out_path.c_str());
  }
  if (!check_path.empty()) {
    std::ifstream in{check_path, std::ios::binary};
    std::stringstream committed;
    committed << in.rdbuf();
    if (!in.good() && !in.eof()) {
      std::fprintf(stderr, "divepilot-dbc: cannot read %s\n", check_path.c_str());
      return 2;
    }
    if (committed.str() != dbc) {
      std::fprintf(stderr, "divepilot-dbc: %s differs from the message table; regenerate with "
                   "divepilot-dbc --out %s\n", check_path.c_str(), check_path.c_str());
      status = 1;
    } else {
      std::printf("%s matches the message table\n", check_path.c_str());
    }
  }
  if (out_path.empty() && check_path.empty()) std::cout << dbc;
  std::fputs(divepilot::hal::can::bus_load_report(bitrate, cycle_hz).c_str(), out_path.empty() && check_path.empty() ? stderr : stdout);
  return status;
}
