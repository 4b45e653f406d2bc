#pragma once
// A scenario file with its base files merged in: `[scenario] base = "FILE"` names a scenario the
// file builds on (relative to the folder of the file that names it). Tables merge key by key, at
// every depth, the naming file's keys winning; any other value (a number, a string, an array, an
// array of tables such as [[fault]] or [[mission.setpoint]]) replaces the base's whole. A base may
// name its own base; a cycle, a missing file, a folder, an empty, binary or non-TOML file is a
// ConfigError at the `base` key (file:line). `base` itself is not part of the merged document.
//
// Every node of the merged table keeps the source region (file and line) it was parsed from, so
// the loader's messages and its relative paths (vehicle file, seabed CSV, autopilot config) refer
// to the file that defines the value, not to the one that was loaded.

#include <string>
#include <vector>

#include <toml++/toml.h>

namespace divepilot::sil {

struct ScenarioDocument {
  toml::table table;               // the merged document
  std::vector<std::string> bases;  // the base files, nearest first (as resolved, normalised)
};

[[nodiscard]] ScenarioDocument load_scenario_document(const std::string& path);

}  // namespace divepilot::sil
