#pragma once
// The [app] table of the divepilot TOML file: how the flight binary runs (CAN interface, timing
// of the collection, real-time priority), as opposed to what it flies (the control law and its
// parameters, read by app/config through load_core_config()). Start-up code: may allocate/throw.
//
//   [app]
//   can_interface = "can0"        # default for --can
//   collect_window_s = 0.010      # s after the cycle start to wait for the sensor frames
//                                 # (real time), 0 < value < cycle.period_s
//   overrun_tolerance_s = 0.002   # a cycle waking later than this is an overrun, 0 <= value < period
//   lockstep_wait_s = 2.0         # --lockstep: wall-time bound of each receive wait, 0.001 .. 60 s
//   realtime_priority = 80        # SCHED_FIFO priority of the cycle thread, 1 .. 99
//
// Every key is optional; unknown keys in [app] are errors; other tables are not this loader's.

#include <string>

#include "app/config/toml_reader.hpp"
#include "app/flight_timing.hpp"

namespace divepilot::app {

struct AppSettings {
  std::string can_interface{"can0"};
  double collect_window_s{0.010};
  double overrun_tolerance_s{0.002};
  double lockstep_wait_s{2.0};
  int realtime_priority{80};
};

struct SettingsResult {
  bool ok{true};
  std::string message;  // "FILE:LINE: key 'app.KEY' = VALUE: REASON; accepted RANGE" on failure
};

/// Reads [app] of a parsed file over `out` (the flight binary parses its file once and hands the
/// same reader to the core's configuration); throws config::ConfigError. On failure `out` is unchanged.
void read_app_settings(config::TomlReader& root, double period_s, AppSettings& out);

/// Reads [app] of `path` over `out`; `period_s` (the cycle period) bounds the window keys. On
/// failure `out` is unchanged.
[[nodiscard]] SettingsResult load_app_settings(const std::string& path, double period_s, AppSettings& out);

/// Same from text; `source_name` stands for the file in messages.
[[nodiscard]] SettingsResult parse_app_settings(const std::string& toml_text, const std::string& source_name,
                                                double period_s, AppSettings& out);

/// The cycle's timing from the period and these settings (the flight binary and divepilot-sim's
/// single-process mode configure FlightCycle the same way through this).
[[nodiscard]] FlightTiming flight_timing(double period_s, const AppSettings& settings, bool lockstep) noexcept;

}  // namespace divepilot::app
