#pragma once
// Autopilot/vehicle configuration read from TOML at start-up (vehicle computer and host tools).
// Not flight code: it runs once before the cycle starts, may allocate and uses std::string for
// its error messages. Every key carries its unit in the name; missing keys keep the defaults of
// autopilot::AutopilotConfig; bad ones are reported with the key, the value and the range, and
// keys the loader does not know are errors (a misspelt key must not silently keep a default).
// The [app] table belongs to the flight binary (app/app_settings) and is not read here.

#include <string>

#include "autopilot/autopilot_config.hpp"

namespace divepilot::app::config {

// The core's configuration is the flight code's own struct; this library only reads it from TOML.
using AutopilotConfig = autopilot::AutopilotConfig;
using autopilot::Law;
using control::StateSource;

struct LoadResult {
  bool ok{true};
  std::string message;  // "file:key: value ... (accepted: ...)" on failure
};

/// Reads `path` over the defaults in `out`. On failure `out` is left as it was.
[[nodiscard]] LoadResult load_autopilot_config(const std::string& path, AutopilotConfig& out);

/// Same, from TOML text (`source_name` is used in messages).
[[nodiscard]] LoadResult parse_autopilot_config(const std::string& toml_text,
                                                const std::string& source_name,
                                                AutopilotConfig& out);

}  // namespace divepilot::app::config
