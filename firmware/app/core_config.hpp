#pragma once
// The seam between the flight binary and the control-law configuration: app/config's TOML
// loader fills autopilot::AutopilotConfig (every key but the [app] table, which app_settings reads).

#include <string>
#include <vector>

#include "autopilot/autopilot_config.hpp"

namespace divepilot::app {

struct CoreConfigResult {
  bool ok{true};
  std::string message;  // "FILE:LINE: KEY = VALUE: allowed RANGE" on failure
  std::string resolved_json;  // on success: every key as read or defaulted (--check --json)
};

/// A non-empty `law` (--law) replaces the file's autopilot.law.
[[nodiscard]] CoreConfigResult load_core_config(const std::string& path, autopilot::AutopilotConfig& out,
                                                const std::string& law = {});

/// The law named on a command line (--law) in place of the file's autopilot.law: a name of the
/// law table (autopilot/law_table.hpp); an empty name changes nothing.
[[nodiscard]] CoreConfigResult override_law(const std::string& name, autopilot::AutopilotConfig& out);

/// From the law table: "smc, adaptive_smc, ..."; the names as a list (for CLI11's IsMember);
/// one line per law, "name  description [config section]" (--list-laws).
[[nodiscard]] std::string law_names();
[[nodiscard]] std::vector<std::string> law_name_list();
[[nodiscard]] std::string law_table_text();

}  // namespace divepilot::app
