#pragma once
// The seam between the flight binary and the control-law configuration: app/config's TOML
// loader fills autopilot::AutopilotConfig (every key but the [app] table, which app_settings reads).

#include <string>
#include <vector>

#include "app/app_settings.hpp"
#include "autopilot/autopilot_config.hpp"

namespace divepilot::app {

struct CoreConfigResult {
  bool ok{true};
  std::string message;  // "FILE:LINE: key 'K' = VALUE: REASON; accepted RANGE" on failure
  std::string resolved_json;  // on success: every key as read or defaulted (--check --json)
};

/// Parses `path` once and reads the core's configuration (a non-empty `law`, --law, replaces the
/// file's autopilot.law) and the [app] table over `core` and `settings`; on failure neither changes.
[[nodiscard]] CoreConfigResult load_flight_config(const std::string& path, const std::string& law,
                                                  autopilot::AutopilotConfig& core, AppSettings& settings);

/// From the law table: one line per law, "name  description [config section]" (--list-laws).
[[nodiscard]] std::string law_table_text();

}  // namespace divepilot::app
