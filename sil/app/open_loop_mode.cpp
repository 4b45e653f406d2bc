#include "open_loop_mode.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/cli_checks.hpp"
#include "physics/toml_reader.hpp"
#include "physics/open_loop.hpp"
#include "physics/scenario.hpp"

namespace divepilot::sil::app {

void add_open_loop_options(CLI::App& cli, OpenLoopOptions& o) {
  cli.add_option("--plane", o.plane_rad, "open loop: stern-plane command (rad; +ve dives), clipped by the servo limit")
      ->check(divepilot::app::cli::finite_range(-1.0, 1.0));
  cli.add_option("--rpm", o.rpm, "open loop: thruster command (rpm), clipped by the thruster limit")
      ->check(divepilot::app::cli::finite_range(-1e5, 1e5));
}

int run_open_loop_mode(const std::string& scenario_file, const OpenLoopOptions& o) {
  if (o.out_dir.empty()) {
    std::cerr << "divepilot-sim: --open-loop needs --out DIR\n";
    return 2;
  }
  Scenario scenario;
  try {
    scenario = load_scenario(scenario_file);
  } catch (const ConfigError& e) {
    std::cerr << "divepilot-sim: " << e.what() << "\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  const std::string path = (std::filesystem::path(o.out_dir) / "open_loop.csv").string();
  std::ofstream out(path);
  if (ec || !out) {
    std::cerr << "divepilot-sim: cannot write " << path << "\n";
    return 1;
  }
  Simulation sim(scenario);
  const long rows = run_open_loop(sim, Commands{o.plane_rad, o.rpm}, o.duration_s.value_or(scenario.duration_s), out);
  out.close();
  if (!out) {
    std::cerr << "divepilot-sim: write failed: " << path << "\n";
    return 1;
  }
  std::cout << "divepilot-sim: " << scenario.name << ": " << rows << " rows, " << sim.time_s() << " s -> " << path
            << "\n";
  return 0;
}

}  // namespace divepilot::sil::app
