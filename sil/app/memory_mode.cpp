#include "memory_mode.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "app/app_settings.hpp"
#include "app/core_config.hpp"
#include "app/csv_log.hpp"
#include "app/cycle_record.hpp"
#include "app/event_log.hpp"
#include "app/flight_cycle.hpp"
#include "autopilot/autopilot.hpp"
#include "devices/bus_devices.hpp"
#include "devices/lockstep_emulator.hpp"
#include "divepilot/hal/memory/lockstep_clock.hpp"
#include "divepilot/hal/memory/memory_bus.hpp"
#include "divepilot/hal/memory/memory_can_port.hpp"
#include "divepilot/hal/posix/monotonic_clock.hpp"
#include "progress_line.hpp"
#include "sim_session.hpp"

namespace divepilot::sil::app {
namespace {

// firmware.csv exactly as divepilot's LogWriter writes it (header line, then csv_log rows), but
// drained by this thread after every cycle: no logging thread, so a fast batch run can never
// overflow the ring and drop rows (which would change the log_drops column).
class FirmwareLog {
 public:
  ~FirmwareLog() {
    if (file_ != nullptr) std::fclose(file_);
  }
  bool open(const std::string& dir, std::string& error) {
    const std::string path = dir + "/firmware.csv";
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) {
      error = "cannot write " + path + ": " + std::strerror(errno);
      return false;
    }
    ring_ = std::make_unique<divepilot::app::LogRing>();
    const std::string header = divepilot::app::csv_header();
    std::fputs(header.c_str(), file_);
    std::fputc('\n', file_);
    return true;
  }
  [[nodiscard]] divepilot::app::LogRing* ring() noexcept { return ring_.get(); }
  // The mode, fault and rejection lines divepilot's logging thread prints (unless --quiet).
  void print_events(bool on) noexcept { events_ = on; }
  void drain() noexcept {
    if (!ring_) return;
    divepilot::app::CycleRecord r;
    while (ring_->pop(r)) {
      divepilot::app::write_csv_row(file_, r);
      if (events_) divepilot::app::write_event_lines(stderr, r);
    }
  }
  bool close() {
    drain();
    if (file_ == nullptr) return true;
    const bool ok = std::fflush(file_) == 0 && std::ferror(file_) == 0;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    return ok && closed;
  }

 private:
  std::FILE* file_{nullptr};
  std::unique_ptr<divepilot::app::LogRing> ring_;
  bool events_{false};
};

}  // namespace

bool memory_mode_available() noexcept { return true; }

int run_memory_mode(const SimOptions& o) {

  if (o.realtime) {
    std::fprintf(stderr, "divepilot-sim: --bus memory runs in lockstep only (--realtime needs two processes on CAN)\n");
    return kExitBadInput;
  }
  SessionInputs in;
  if (const int rc = load_session_inputs(o, in); rc != kExitOk) return rc;
  const std::string config_path = o.autopilot_config.empty() ? in.scenario.autopilot_config : o.autopilot_config;
  if (config_path.empty()) {
    std::fprintf(stderr, "divepilot-sim: --bus memory needs --autopilot-config FILE or an [autopilot] config in the scenario\n");
    return kExitBadInput;
  }

  // The autopilot, configured and designed exactly as divepilot's main() does it.
  autopilot::AutopilotConfig core;
  divepilot::app::AppSettings settings;
  const std::string law = o.law.empty() ? in.scenario.autopilot_law : o.law;
  if (const auto r = divepilot::app::load_flight_config(config_path, law, core, settings); !r.ok) {
    std::fprintf(stderr, "divepilot-sim: %s\n", r.message.c_str());
    return kExitBadInput;
  }
  const double sim_period = 1.0 / in.scenario.control_rate_hz;
  if (std::abs(core.cycle_period_s - sim_period) > 1e-9) {
    std::fprintf(stderr, "divepilot-sim: %s: cycle.period_s = %g s but the scenario's control period is %g s\n",
                 config_path.c_str(), core.cycle_period_s, sim_period);
    return kExitBadInput;
  }
  auto autopilot = std::make_unique<autopilot::Autopilot>();
  if (const auto st = autopilot->init(core); !st.ok()) {
    std::fprintf(stderr, "divepilot-sim: %s: the control law cannot be designed from this configuration: %s\n",
                 config_path.c_str(), st.message);
    return kExitBadInput;
  }

  RunDirectory dir;
  FirmwareLog firmware_log;
  firmware_log.print_events(!o.quiet);
  std::string error;
  if (!o.out_dir.empty() && (!dir.open(o.out_dir, error) || !firmware_log.open(o.out_dir, error))) {
    std::fprintf(stderr, "divepilot-sim: %s\n", error.c_str());
    return kExitSystem;
  }

  hal::memory::MemoryBus bus;
  hal::memory::LockstepClock flight_clock;  // the autopilot's clock: simulated time
  hal::posix::MonotonicClock wall;          // the emulators' waits are bounded in wall time
  const auto flight_filters = divepilot::app::FlightCycle::can_filters();
  hal::memory::MemoryCanPort flight_port(bus, flight_clock, flight_filters);
  const auto sim_filters = devices::BusDevices::filters();
  hal::memory::MemoryCanPort sim_port(bus, wall, sim_filters);

  divepilot::app::FlightTiming timing = divepilot::app::flight_timing(core.cycle_period_s, settings, true);
  // One thread: the simulator has queued every frame of the cycle before the autopilot collects,
  // so a frame not there will never come (a dropout, a silent node). Waiting app.lockstep_wait_s
  // for it would only cost wall time, cycle after cycle of a fault.
  timing.lockstep_wait = hal::Nanoseconds{0};
  divepilot::app::FlightCycle cycle(flight_port, flight_clock, *autopilot, timing, firmware_log.ring());

  Simulation sim(in.scenario);
  devices::BusDevices nodes(in.scenario, in.devices);
  nodes.sample(sim);
  // Everything is in one thread, so every frame is already queued when its reader looks: waits
  // only happen for frames that will never come (a device left out), bounded by command_wait_s.
  devices::LockstepEmulator emulator(sim, nodes, sim_port, wall, hal::from_seconds(o.command_wait_s));
  dir.truth_row(sim, nodes.commands().commands());

  std::fprintf(stderr,
               "divepilot-sim: single process on the in-memory bus (autopilot FlightCycle + simulator, lockstep), "
               "not the divepilot binary over CAN\n");
  ProgressLine progress(in.duration_s, !o.quiet);
  // Slot 0 one period after start, as divepilot does, so both logs carry the same stamps.
  cycle.start_at(flight_clock.now() + timing.period);
  std::string end = "completed";
  int status = kExitOk;
  for (std::int64_t k = 0; k < in.steps; ++k) {
    cycle.begin();
    const devices::SyncWait w = emulator.answer_sync(hal::from_seconds(o.command_wait_s));
    if (w != devices::SyncWait::kAnswered) {
      end = devices::to_string(w);
      status = kExitRunFailed;
      break;
    }
    (void)cycle.finish();
    emulator.complete_cycle();
    firmware_log.drain();
    dir.truth_row(sim, emulator.applied());
    progress.update(sim.time_s());
  }
  cycle.send_stop();
  progress.finish(sim.time_s());

  if (!firmware_log.close()) {
    std::fprintf(stderr, "divepilot-sim: write failed: %s/firmware.csv\n", o.out_dir.c_str());
    status = kExitSystem;
  }
  if (!dir.close(error)) {
    std::fprintf(stderr, "divepilot-sim: %s\n", error.c_str());
    status = kExitSystem;
  }
  const devices::LockstepCounters lockstep = emulator.counters();
  RunSummary s;
  s.mode = "lockstep/memory";
  s.end = end;
  s.steps = emulator.step();
  s.simulated_s = sim.time_s();
  s.wall_s = progress.wall_s();
  s.devices = &nodes;
  s.lockstep = &lockstep;
  report(in, s, dir, o.quiet);
  const auto& fs = cycle.statistics();
  if (!o.quiet) {
    std::fprintf(stderr, "divepilot-sim: autopilot: %llu cycles, %llu missed frames, %llu log drops\n",
                 static_cast<unsigned long long>(fs.cycles), static_cast<unsigned long long>(fs.missed_frames),
                 static_cast<unsigned long long>(fs.log_drops));
  }
  return status;
}

}  // namespace divepilot::sil::app
