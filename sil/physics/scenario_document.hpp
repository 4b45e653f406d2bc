#pragma once
// A scenario file with its base files merged in: `[scenario] base = "FILE"` names a scenario the
// file builds on (relative to the folder of the file that names it), merged as every TOML file of
// the project builds on a base (app/config/base_files.hpp): tables key by key, any other value
// (an array of tables such as [[fault]] or [[mission.setpoint]] too) replacing the base's whole.
// The merged nodes keep their source regions, so the loader's messages and its relative paths
// (vehicle file, seabed CSV, autopilot config) refer to the file that defines the value.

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
