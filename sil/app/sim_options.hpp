#pragma once
// The command line of divepilot-sim's bus modes (everything but --open-loop), as plain values.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace divepilot::sil::app {

enum class BusKind { kSocketCan, kMemory };

struct SimOptions {
  std::string scenario;
  std::string can_interface{"vcan0"};
  bool realtime{false};             // default: lockstep
  BusKind bus{BusKind::kSocketCan};
  std::string autopilot_config;     // --bus memory: the divepilot configuration file (default: the scenario's [autopilot] config)
  std::string law;                  // --bus memory: law instead of the configuration's
  std::string out_dir;              // DIR/truth.csv, DIR/sim.json (and DIR/firmware.csv with --bus memory)
  std::optional<double> duration_s; // overrides the scenario's
  std::optional<std::uint64_t> seed;
  std::vector<std::string> no_device;
  std::string pressure_feed;        // UNIX datagram socket of an external pressure-sensor peer
  double command_wait_s{2.0};       // lockstep: wall-time bound of each wait for the autopilot
  double start_wait_s{60.0};        // wall time to wait for the autopilot's first SYNC
  bool start_on_signal{false};      // --start-signal: that wait counts from SIGUSR1 (start_wait.hpp)
  bool quiet{false};
};

// Exit statuses of divepilot-sim (also in --help).
inline constexpr int kExitOk = 0;
inline constexpr int kExitSystem = 1;     // CAN interface or output files refused
inline constexpr int kExitBadInput = 2;   // command line, scenario or configuration
inline constexpr int kExitRunFailed = 3;  // the run could not complete (the autopilot stopped answering, link down)

}  // namespace divepilot::sil::app
