#pragma once
// Autopilot/vehicle configuration read from TOML at start-up (vehicle computer and host tools).
// Not flight code: it runs once before the cycle starts, may allocate and uses std::string for
// its error messages. Every key carries its unit in the name; missing keys keep the defaults of
// autopilot::AutopilotConfig; bad ones are reported with the key, the value and the range, and
// keys the loader does not know are errors (a misspelt key must not silently keep a default).
// The [app] table belongs to the flight binary (app/app_settings) and is not read here.
// A configuration may build on another: a top-level `base = "FILE"` (relative to its folder)
// merges it under this file's keys (app/config/base_files.hpp), so a variant states only what
// differs and messages still name the file and line each value came from.

#include <string>
#include <string_view>

#include "app/config/toml_reader.hpp"
#include "autopilot/autopilot_config.hpp"

namespace divepilot::app::config {

// The core's configuration is the flight code's own struct; this library only reads it from TOML.
using AutopilotConfig = autopilot::AutopilotConfig;
using autopilot::Law;
using control::StateSource;

struct LoadResult {
  bool ok{true};
  std::string message;  // "FILE:LINE: key 'K' = VALUE: REASON; accepted RANGE" on failure (toml_reader.hpp)
  // On success: every key the loader reads, as JSON in the file's own keys and units, with the
  // file's value or the default (a key read only when present, abort.rpm, only then).
  std::string resolved_json;
};

/// Parses an autopilot configuration file with its chain of bases merged in (ConfigError on a bad
/// file or base). What the flight binary, the loaders below and the design tool read.
[[nodiscard]] toml::table parse_autopilot_file(const std::string& path);
/// Same for TOML text; `source_name` stands for its file (a relative base is looked for in its folder).
[[nodiscard]] toml::table parse_autopilot_text(const std::string& toml_text, const std::string& source_name);

/// Reads every key but [app] of a parsed file over the defaults in `out` and returns the resolved
/// values as JSON (--check --json); throws ConfigError (`out` is then unchanged). The flight binary
/// parses its file once and reads [app] from the same table (app_settings.hpp).
[[nodiscard]] std::string read_autopilot_config(const toml::table& root, const std::string& source_name,
                                                AutopilotConfig& out, std::string_view law_override = {});

/// Reads `path` over the defaults in `out`. On failure `out` is left as it was. A non-empty
/// `law_override` (a name of the law table, as --law) replaces autopilot.law.
[[nodiscard]] LoadResult load_autopilot_config(const std::string& path, AutopilotConfig& out,
                                               std::string_view law_override = {});

/// Same, from TOML text (`source_name` is used in messages).
[[nodiscard]] LoadResult parse_autopilot_config(const std::string& toml_text,
                                                const std::string& source_name,
                                                AutopilotConfig& out, std::string_view law_override = {});

}  // namespace divepilot::app::config
