// The control-law part of the configuration file is read by app/config (the same loader the
// design tool uses), so the flight binary and divepilot-design agree on every key.
#include "app/core_config.hpp"

#include "app/config/autopilot_config.hpp"

namespace divepilot::app {

CoreConfigResult load_core_config(const std::string& path, autopilot::AutopilotConfig& out) {
  const config::LoadResult r = config::load_autopilot_config(path, out);
  return {r.ok, r.message};
}

CoreConfigResult override_law(const std::string& name, autopilot::AutopilotConfig& out) {
  if (name.empty()) return {};
  for (const auto law : {autopilot::Law::smc, autopilot::Law::adaptive_smc, autopilot::Law::self_tuning_smc}) {
    if (name == autopilot::to_string(law)) {
      out.law = law;
      return {};
    }
  }
  return {false, "--law: value \"" + name + "\" (accepted: smc, adaptive_smc, self_tuning_smc)"};
}

}  // namespace divepilot::app
