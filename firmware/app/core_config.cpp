// The control-law part of the configuration file is read by app/config (the same loader the
// design tool uses), so the flight binary and divepilot-design agree on every key.
#include "app/core_config.hpp"

#include "app/config/autopilot_config.hpp"

namespace divepilot::app {

CoreConfigResult load_core_config(const std::string& path, autopilot::AutopilotConfig& out) {
  const config::LoadResult r = config::load_autopilot_config(path, out);
  return {r.ok, r.message};
}

}  // namespace divepilot::app
