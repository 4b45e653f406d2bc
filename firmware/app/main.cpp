// divepilot: the flight binary. Loads the configuration, opens the CAN interface, designs the
// laws, starts the logging thread, enters real time and runs FlightCycle until told to stop;
// then plane neutral, thruster zero, a last status frame, the log flushed and one summary line.
// The same binary flies the vehicle (can0, wall clock) and the SIL (vcan0, --lockstep).
//
// Exit status: 0 after a clean stop; 1 when the system refuses (CAN interface, log file);
// 2 for bad usage or configuration (the message names file, line, key, value and range).

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/app_settings.hpp"
#include "app/cli_checks.hpp"
#include "app/config/law_names.hpp"
#include "app/core_config.hpp"
#include "app/csv_log.hpp"
#include "app/cycle_record.hpp"
#include "app/event_log.hpp"
#include "app/flight_cycle.hpp"
#include "app/flight_loop.hpp"
#include "app/log_writer.hpp"
#include "app/realtime.hpp"
#include "app/shutdown_signal.hpp"
#include "autopilot/autopilot.hpp"
#include "autopilot/law_table.hpp"
#include "divepilot/hal/clock.hpp"
#include "divepilot/hal/memory/lockstep_clock.hpp"
#include "divepilot/hal/memory/memory_can_port.hpp"
#include "divepilot/hal/posix/monotonic_clock.hpp"
#include "divepilot/hal/posix/service_notify.hpp"
#include "divepilot/hal/socketcan/socketcan_port.hpp"

namespace {

using namespace divepilot;
using app::FlightCycle;

// Both back ends refuse a filter list they cannot hold; the autopilot's must fit both.
static_assert(FlightCycle::can_filters().size() <= hal::socketcan::SocketCanPort::kMaxFilters &&
                  FlightCycle::can_filters().size() <= hal::memory::MemoryCanPort::kMaxFilters,
              "the autopilot's CAN filters do not fit the ports");

constexpr int kExitOk = 0;
constexpr int kExitSystem = 1;
constexpr int kExitUsage = 2;

struct Options {
  std::string config;
  std::string can;
  bool lockstep{false};
  std::string log_dir;
  double duration_s{0.0};
  std::uint64_t cycles{0};
  bool quiet{false};
  std::string law;
  bool check{false};
  bool json{false};
};

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "divepilot: %s\n", message.c_str());
  return code;
}

int fly(const Options& opt) {
  autopilot::AutopilotConfig core;
  app::AppSettings settings;
  const app::CoreConfigResult loaded = app::load_flight_config(opt.config, opt.law, core, settings);
  if (!loaded.ok) return fail(kExitUsage, loaded.message);
  const std::string iface = opt.can.empty() ? settings.can_interface : opt.can;

  // The core is designed once, here; a design failure is a configuration error.
  auto autopilot = std::make_unique<autopilot::Autopilot>();
  if (const auto st = autopilot->init(core); !st.ok()) {
    return fail(kExitUsage, opt.config + ": the control law cannot be designed from this configuration: " + st.message);
  }
  if (opt.check) {
    if (opt.json) {
      std::fputs(loaded.resolved_json.c_str(), stdout);
    } else {
      std::printf("divepilot: %s: configuration valid, law %s designed\n", opt.config.c_str(),
                  autopilot::to_string(core.law));
    }
    return kExitOk;
  }

  hal::posix::MonotonicClock wall_clock;
  hal::memory::LockstepClock lockstep_clock;
  hal::Clock& clock = opt.lockstep ? static_cast<hal::Clock&>(lockstep_clock) : wall_clock;

  hal::socketcan::SocketCanPort port{clock};
  // Lockstep logs must be the same bits every run: stamp with the (simulated) port clock.
  const hal::socketcan::SocketCanOptions can_options{opt.lockstep ? hal::socketcan::TimestampSource::kClock
                                                                  : hal::socketcan::TimestampSource::kKernel};
  const auto filters = FlightCycle::can_filters();
  if (port.open(iface, filters, can_options) != hal::socketcan::OpenStatus::kOk) {
    return fail(kExitSystem, port.error_text());
  }

  const app::FlightTiming timing = app::flight_timing(core.cycle_period_s, settings, opt.lockstep);

  // Start-up allocations happen here, before real time and before the first cycle.
  std::unique_ptr<app::LogRing> ring;
  std::unique_ptr<app::LogWriter<app::CycleRecord, app::kLogRingCapacity>> writer;
  std::FILE* log_file = nullptr;
  const std::string header = app::csv_header();
  if (!opt.log_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt.log_dir, ec);
    const std::string path = opt.log_dir + "/firmware.csv";
    log_file = std::fopen(path.c_str(), "w");
    if (log_file == nullptr) return fail(kExitSystem, "cannot write " + path + ": " + std::strerror(errno));
  }
  // The logging thread also writes the event lines (transitions, faults, rejections) on stderr,
  // so it runs without a log file too unless --quiet.
  if (log_file != nullptr || !opt.quiet) {
    ring = std::make_unique<app::LogRing>();
    writer = std::make_unique<app::LogWriter<app::CycleRecord, app::kLogRingCapacity>>(
        *ring, log_file, header.c_str(), &app::write_csv_row, opt.quiet ? nullptr : stderr,
        opt.quiet ? nullptr : &app::write_event_lines);
    writer->start();  // before SCHED_FIFO: the logging thread keeps normal scheduling
  }

  FlightCycle cycle{port, clock, *autopilot, timing, ring.get()};
  app::install_shutdown_handlers();
  if (!opt.lockstep) {
    const app::RealtimeResult rt = app::enter_realtime(settings.realtime_priority);
    if (!rt.warning.empty()) std::fprintf(stderr, "divepilot: warning: %s\n", rt.warning.c_str());
  }
  if (!opt.quiet) {
    std::fprintf(stderr, "divepilot: %s, %s clock, %.0f Hz, law %s, log %s\n", iface.c_str(),
                 opt.lockstep ? "lockstep" : "monotonic", 1.0 / core.cycle_period_s, autopilot::to_string(core.law),
                 opt.log_dir.empty() ? "off" : (opt.log_dir + "/firmware.csv").c_str());
  }

  // Ready: socket bound with its filters, laws designed, logging thread up. A supervisor (the SIL
  // harness, or systemd for a Type=notify service) starts what depends on us only now.
  if (const auto n = hal::posix::notify_service("READY=1"); n.status == hal::posix::NotifyStatus::kFailed) {
    std::fprintf(stderr, "divepilot: warning: readiness notification: %s\n", n.error_text.c_str());
  }

  // First slot one period from now: the logging thread and the devices get a moment to settle.
  cycle.start_at(clock.now() + timing.period);
  const app::LoopLimits limits{opt.cycles, opt.duration_s, &app::shutdown_requested};
  const app::StopReason why = app::run_flight(cycle, limits);
  (void)hal::posix::notify_service("STOPPING=1");

  std::uint64_t rows = 0;
  if (writer) {
    writer->stop();  // drains the ring and flushes
    rows = log_file != nullptr ? writer->rows_written() : 0;
    writer.reset();  // before fclose: its destructor flushes the file once more
  }
  if (log_file != nullptr && std::fclose(log_file) != 0) {
    std::fprintf(stderr, "divepilot: warning: closing %s/firmware.csv: %s\n", opt.log_dir.c_str(), std::strerror(errno));
  }

  const app::FlightStatistics& s = cycle.statistics();
  if (!opt.quiet) {
    std::fprintf(stderr,
                 "divepilot: stopped (%s): %llu cycles, %llu overruns (%llu late starts, %llu late finishes, "
                 "%llu skipped slots), %llu missed frames in %llu cycles, %llu rows logged, %llu log drops, %llu send failures, "
                 "%llu EMCY sent\n",
                 why == app::StopReason::kRequested && app::shutdown_signal() != 0
                     ? (app::shutdown_signal() == SIGINT ? "SIGINT" : "SIGTERM")
                     : app::to_string(why),
                 static_cast<unsigned long long>(s.cycles), static_cast<unsigned long long>(s.overruns),
                 static_cast<unsigned long long>(s.late_starts), static_cast<unsigned long long>(s.late_finishes),
                 static_cast<unsigned long long>(s.skipped_slots), static_cast<unsigned long long>(s.missed_frames),
                 static_cast<unsigned long long>(s.incomplete_cycles), static_cast<unsigned long long>(rows),
                 static_cast<unsigned long long>(s.log_drops),
                 static_cast<unsigned long long>(s.send_failures), static_cast<unsigned long long>(s.emergencies));
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App cli{
      "divepilot: dive-plane autopilot of the AUV. Each cycle: SYNC on the CAN bus, collect the sensor\n"
      "frames until all devices answered or the deadline, step the autopilot, send the stern-plane and\n"
      "thruster commands and AUTOPILOT_STATUS, log one row. Stops on SIGINT/SIGTERM (or a limit) with\n"
      "the plane neutral, the thruster at zero and a last status frame (mode idle).\n"
      "Started with NOTIFY_SOCKET set (systemd Type=notify, the SIL harness), it sends READY=1 there once the\n"
      "CAN socket is bound with its filters and the laws are designed, and STOPPING=1 when it stops.\n"
      "Exit status: 0 clean stop, 1 CAN interface or log file refused, 2 bad usage or configuration.",
      "divepilot"};
  cli.add_option("--config", opt.config,
                 "TOML configuration: control law ([cycle], [vehicle], [smc], ...) and [app] (required)")
      ->type_name("FILE");
  bool list_laws = false;
  cli.add_flag("--list-laws", list_laws, "Print the control laws (name, description, config section) and exit");
  cli.add_option("--can", opt.can, "CAN interface (default: app.can_interface of the config, else can0)")
      ->type_name("IFACE");
  cli.add_flag("--lockstep", opt.lockstep,
               "Lockstep SIL clock: time advances by one period per cycle and each receive waits at most "
               "app.lockstep_wait_s of wall time (default 2 s); no real-time scheduling");
  cli.add_option("--log", opt.log_dir, "Write DIR/firmware.csv (one row per cycle, by a low-priority thread)")
      ->type_name("DIR");
  cli.add_option("--duration", opt.duration_s, "Stop after S seconds of flight-clock time (simulated in lockstep)")
      ->check(app::cli::finite_positive())
      ->type_name("S");
  cli.add_option("--cycles", opt.cycles, "Stop after N cycles")
      ->check(app::cli::unsigned_range(1, std::uint64_t{1} << 62))->type_name("N");
  cli.add_flag("--quiet", opt.quiet,
               "No start-up, event (mode changes, faults, rejected requests) and summary lines on stderr "
               "(errors and warnings still go there)");
  cli.add_option("--law", opt.law, "Control law instead of the config's autopilot.law (see --list-laws)")
      ->check(CLI::IsMember(app::config::law_names()))
      ->type_name("NAME");
  cli.add_flag("--check", opt.check, "Load the configuration and design the law, then exit (0 valid, 2 not)");
  cli.add_flag("--json", opt.json,
               "With --check: print the configuration as loaded instead, as JSON (every key the loader reads, "
               "with the file's value or the default; --law applied)")
      ->needs("--check");
  app::cli::add_version_flag(cli, "divepilot");
  static_assert(kExitUsage == 2, "app::cli::parse exits 2 on a usage error");
  if (const auto done = app::cli::parse(cli, argc, argv, "divepilot")) return *done;
  if (list_laws) {
    std::fputs(app::law_table_text().c_str(), stdout);
    return kExitOk;
  }
  if (opt.config.empty()) {
    std::fprintf(stderr, "divepilot: --config is required (see --help)\n");
    return kExitUsage;
  }
  return fly(opt);
}
