// divepilot-sim: the SIL's simulated vehicle. main() only parses the command line and dispatches
// to a mode; each mode lives in its own file:
//   can_mode.cpp      (default) every device node on a SocketCAN interface, facing `divepilot`;
//   memory_mode.cpp   --bus memory: simulator and the autopilot's FlightCycle in one process;
//   open_loop_mode.cpp --open-loop: fixed commands, no autopilot.

#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "app/config/law_names.hpp"
#include "app/cli_checks.hpp"
#include "can_mode.hpp"
#include "devices/emulated_devices.hpp"
#include "memory_mode.hpp"
#include "open_loop_mode.hpp"
#include "physics/toml_reader.hpp"
#include "physics/scenario.hpp"
#include "physics/scenario_json.hpp"
#include "sim_options.hpp"

namespace sil_app = divepilot::sil::app;

int main(int argc, char** argv) {
  CLI::App cli{
      "divepilot-sim: simulated AUV (vehicle, actuators, environment, sensors) driven by a scenario file, answering\n"
      "on the CAN bus as every device node: pressure sensor, attitude sensor, stern-plane servo, thruster, both echo\n"
      "sounders, the speed log and the mission computer (which plays the scenario's [mission] set points at 10 Hz, arms the\n"
      "autopilot, then asks for each leg's mode), with 1 Hz heartbeats from each. The scenario's [[fault]] tables\n"
      "inject faults (sil/scenarios/faults/README.md). Start it first, then `divepilot --lockstep` on the same bus.\n"
      "Lockstep (default): each SYNC is answered with the sensor frames for t_k, that cycle's commands are awaited\n"
      "(--command-wait; a missing one holds the last command and is counted), then the simulation integrates to\n"
      "t_k+1. Real time (--realtime): the simulation integrates on the wall clock and SYNC only triggers the sensor\n"
      "frames. Started with NOTIFY_SOCKET set (sd_notify protocol), it sends READY=1 there once its CAN socket is\n"
      "bound with its filters and its output files are open.",
      "divepilot-sim"};
  sil_app::SimOptions o;
  sil_app::OpenLoopOptions open_loop_options;
  bool open_loop = false;
  bool lockstep = false;
  std::string bus = "socketcan";

  // The files are checked by the TOML reader (one line naming the file and what is wrong with it).
  cli.add_option("--scenario", o.scenario, "scenario file (TOML, sil/scenarios/README.md)")->required();
  cli.add_option("--can", o.can_interface, "SocketCAN interface to answer on")->capture_default_str();
  auto* lockstep_flag = cli.add_flag("--lockstep", lockstep, "lockstep with the autopilot's SYNC (the default)");
  cli.add_flag("--realtime", o.realtime, "integrate on the wall clock; SYNC only triggers the sensor frames")
      ->excludes(lockstep_flag);
  cli.add_option("--bus", bus,
                 "socketcan: devices on --can, facing the divepilot binary; memory: ONE process running the "
                 "simulator and the autopilot's FlightCycle on an in-memory bus (fast batch runs; needs "
                 "--autopilot-config; writes firmware.csv too)")
      ->check(CLI::IsMember({"socketcan", "memory"}))
      ->capture_default_str();
  cli.add_option("--autopilot-config", o.autopilot_config,
                 "--bus memory: divepilot's configuration file (TOML; default: the scenario's [autopilot] config)");
  cli.add_option("--law", o.law, "--bus memory: control law instead of the configuration's (or the scenario's)")
      ->check(CLI::IsMember(divepilot::app::config::law_names()));
  bool check = false;
  bool check_json = false;
  auto* check_flag = cli.add_flag("--check", check, "load and validate the scenario, then exit (0 valid, 2 not)");
  cli.add_flag("--json", check_json,
               "with --check: print the fully resolved scenario (base files merged, defaults filled in) as JSON "
               "on stdout instead of the one-line verdict")
      ->needs(check_flag);
  cli.add_option("--out", o.out_dir,
                 "output folder (created): truth.csv (one row per step) and sim.json (counters); with --bus memory "
                 "also firmware.csv; with --open-loop open_loop.csv");
  cli.add_option("--duration", o.duration_s, "run time in simulated seconds (default: the scenario's duration_s)")
      ->check(divepilot::app::cli::finite_range(0.0, 1e6));
  cli.add_option("--seed", o.seed, "random seed, overriding the scenario's [scenario] seed")
      ->check(divepilot::app::cli::unsigned_range());
  cli.add_option("--no-device", o.no_device,
                 std::string("leave this device node to someone else on the bus (repeatable): ") +
                     divepilot::sil::devices::device_names_list() + " (not the actuators)");
  cli.add_option("--pressure-feed", o.pressure_feed,
                 "bus modes over CAN: send each step's pressure-sensor output as a datagram to this UNIX socket, for an "
                 "external pressure-sensor node (sil/peers/pressure_sensor.py) used with --no-device pressure");
  cli.add_option("--command-wait", o.command_wait_s,
                 "lockstep: wall seconds to wait for each cycle's commands and the next SYNC before holding the last "
                 "command (counted) / giving up")
      ->check(divepilot::app::cli::finite_range(0.001, 600.0))
      ->capture_default_str();
  cli.add_option("--start-wait", o.start_wait_s,
                 "wall seconds to wait for the autopilot's first SYNC, from the moment the simulator is ready "
                 "(or from SIGUSR1 with --start-signal)")
      ->check(divepilot::app::cli::finite_range(0.001, 3600.0))
      ->capture_default_str();
  cli.add_flag("--start-signal", o.start_on_signal,
               "under a harness: --start-wait counts from SIGUSR1, which the harness sends once every process on the "
               "bus is ready; until then the simulator waits for it without a limit (the harness's own readiness "
               "timeout applies)");
  cli.add_flag("--quiet", o.quiet, "no progress line, summary or autopilot event lines (errors still go to stderr)");
  cli.add_flag("--open-loop", open_loop,
               "no bus, no autopilot: fly with fixed commands (--plane, --rpm) and write open_loop.csv to --out");
  sil_app::add_open_loop_options(cli, open_loop_options);
  cli.footer(
      "Exit status: 0 completed; 1 CAN interface or output files refused; 2 bad input (the message names file:line,\n"
      "key, value and range); 3 the run could not complete (e.g. the autopilot stopped answering).");
  divepilot::app::cli::add_version_flag(cli, "divepilot-sim");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e);  // --help, --version
    std::fprintf(stderr, "divepilot-sim: %s (see --help)\n", e.what());  // one line
    return sil_app::kExitBadInput;
  }
  if (check) {
    try {
      const auto sc = divepilot::sil::load_scenario(o.scenario, o.seed);
      if (check_json) {
        std::fputs(divepilot::sil::scenario_json(sc).c_str(), stdout);
      } else {
        std::printf("divepilot-sim: %s: scenario valid (%s, %g s)\n", o.scenario.c_str(), sc.name.c_str(), sc.duration_s);
      }
      return sil_app::kExitOk;
    } catch (const divepilot::sil::ConfigError& e) {
      std::fprintf(stderr, "divepilot-sim: %s\n", e.what());
      return sil_app::kExitBadInput;
    }
  }
  if (open_loop) {
    open_loop_options.out_dir = o.out_dir;
    open_loop_options.duration_s = o.duration_s;
    return sil_app::run_open_loop_mode(o.scenario, open_loop_options);
  }
  o.bus = bus == "memory" ? sil_app::BusKind::kMemory : sil_app::BusKind::kSocketCan;
  if (o.bus == sil_app::BusKind::kMemory) return sil_app::run_memory_mode(o);
  return sil_app::run_can_mode(o);
}
