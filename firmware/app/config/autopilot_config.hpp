#pragma once
// Autopilot/vehicle configuration read from TOML at start-up (vehicle computer and host tools).
// Not flight code: it runs once before the cycle starts, may allocate and uses std::string for
// its error messages. Every key carries its unit in the name; missing keys keep the defaults of
// autopilot::AutopilotConfig; bad ones are reported with the key, the value and the range, and
// keys the loader does not know are errors (a misspelt key must not silently keep a default).
// The [app] table belongs to the flight binary (app/app_settings) and is not read here.

#include <string>
#include <string_view>

#include "autopilot/autopilot_config.hpp"

namespace divepilot::app::config {

// The core's configuration is the flight code's own struct; this library only reads it from TOML.
using AutopilotConfig = autopilot::AutopilotConfig;
using autopilot::Law;
using control::StateSource;

struct LoadResult {
  bool ok{true};
  std::string message;  // "file:key: value ... (accepted: ...)" on failure
  // On success: every key the loader reads, as JSON in the file's own keys and units, with the
  // file's value or the default (a key read only when present, abort.rpm, only then).
  std::string resolved_json;
};

/// Reads `path` over the defaults in `out`. On failure `out` is left as it was. A non-empty
/// `law_override` (a name of the law table, as --law) replaces autopilot.law.
[[nodiscard]] LoadResult load_autopilot_config(const std::string& path, AutopilotConfig& out,
                                               std::string_view law_override = {});

/// Same, from TOML text (`source_name` is used in messages).
[[nodiscard]] LoadResult parse_autopilot_config(const std::string& toml_text,
                                                const std::string& source_name,
                                                AutopilotConfig& out, std::string_view law_override = {});

}  // namespace divepilot::app::config
