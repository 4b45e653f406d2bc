// The configuration file is parsed once; the control-law part is read by app/config (the same
// loader the design tool uses, so the flight binary and divepilot-design agree on every key), the
// [app] table by app_settings.
#include "app/core_config.hpp"

#include <algorithm>

#include "app/config/autopilot_config.hpp"
#include "app/config/toml_reader.hpp"
#include "autopilot/law_table.hpp"

namespace divepilot::app {

CoreConfigResult load_flight_config(const std::string& path, const std::string& law, autopilot::AutopilotConfig& core,
                                    AppSettings& settings) {
  try {
    const toml::table root = config::parse_autopilot_file(path);  // once (bases merged), for both readers
    autopilot::AutopilotConfig c = core;
    CoreConfigResult r{true, {}, config::read_autopilot_config(root, path, c, law)};
    AppSettings s = settings;
    config::TomlReader file(root, path);
    read_app_settings(file, c.cycle_period_s, s);
    core = c;
    settings = s;
    return r;
  } catch (const config::ConfigError& e) {
    return {false, e.what(), {}};
  }
}

std::string law_table_text() {
  std::string s;
  for (const autopilot::LawEntry& e : autopilot::kLaws) {
    std::string name(e.name);
    name.resize(std::max<std::size_t>(name.size() + 1, 18), ' ');
    s += name + std::string(e.description) + " [" + std::string(e.config_section) + "]\n";
  }
  return s;
}

}  // namespace divepilot::app
