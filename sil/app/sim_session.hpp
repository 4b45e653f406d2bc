#pragma once
// What every bus mode of divepilot-sim shares: loading and checking the inputs (scenario, seed,
// duration, --no-device), the run directory (truth.csv per step, sim.json with the counters at
// the end) and the one-line summary on stderr.

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "devices/bus_devices.hpp"
#include "devices/emulated_devices.hpp"
#include "devices/lockstep_emulator.hpp"
#include "physics/scenario.hpp"
#include "physics/simulation.hpp"
#include "sim_options.hpp"

namespace divepilot::sil::app {

struct SessionInputs {
  Scenario scenario;
  devices::DeviceSet devices{devices::DeviceSet::all()};
  double duration_s{0.0};
  std::int64_t steps{0};  // control steps (= autopilot cycles in lockstep)
};

// Returns kExitOk, or kExitBadInput after printing file:line, key, value and range.
[[nodiscard]] int load_session_inputs(const SimOptions& o, SessionInputs& in);

// DIR/truth.csv (tools/lib/divepilot_tools/run_directory.py) and DIR/sim.json. Without --out,
// nothing is written and every call is a no-op.
class RunDirectory {
 public:
  RunDirectory() = default;
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;
  ~RunDirectory();

  // Creates DIR and truth.csv (header written). Returns false with a one-line message.
  [[nodiscard]] bool open(const std::string& dir, std::string& error);
  void truth_row(const Simulation& sim, const Commands& commands) noexcept;
  [[nodiscard]] const std::string& dir() const noexcept { return dir_; }

  // Closes truth.csv; false if the file system refused (disk full).
  [[nodiscard]] bool close(std::string& error);

 private:
  std::string dir_;
  std::FILE* truth_{nullptr};
  std::unique_ptr<char[]> buffer_;
};

struct RunSummary {
  std::string mode;       // "lockstep/socketcan", "realtime/socketcan", "lockstep/memory"
  std::string end;        // "completed" or the cause
  std::int64_t steps{0};
  double simulated_s{0.0};
  double wall_s{0.0};
  const devices::BusDevices* devices{nullptr};
  const devices::LockstepCounters* lockstep{nullptr};  // null in real time
};

// Writes DIR/sim.json (if a directory is open) and prints one summary line (unless quiet).
void report(const SessionInputs& in, const RunSummary& s, const RunDirectory& dir, bool quiet);

}  // namespace divepilot::sil::app
