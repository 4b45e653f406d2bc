#pragma once
// The seam between the flight binary and the control-law configuration: app/config's TOML
// loader fills autopilot::AutopilotConfig (every key but the [app] table, which app_settings reads).

#include <string>

#include "autopilot/autopilot_config.hpp"

namespace divepilot::app {

struct CoreConfigResult {
  bool ok{true};
  std::string message;  // "FILE:LINE: KEY = VALUE: allowed RANGE" on failure
};

[[nodiscard]] CoreConfigResult load_core_config(const std::string& path, autopilot::AutopilotConfig& out);

/// The law named on a command line (--law / tools/sil --controller) in place of the file's
/// autopilot.law: "smc", "adaptive_smc" or "self_tuning_smc"; an empty name changes nothing.
[[nodiscard]] CoreConfigResult override_law(const std::string& name, autopilot::AutopilotConfig& out);

}  // namespace divepilot::app
