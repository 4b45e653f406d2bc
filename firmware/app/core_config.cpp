// The control-law part of the configuration file is read by app/config (the same loader the
// design tool uses), so the flight binary and divepilot-design agree on every key.
#include "app/core_config.hpp"

#include <algorithm>

#include "app/config/autopilot_config.hpp"

namespace divepilot::app {

CoreConfigResult load_core_config(const std::string& path, autopilot::AutopilotConfig& out, const std::string& law) {
  config::LoadResult r = config::load_autopilot_config(path, out, law);
  return {r.ok, std::move(r.message), std::move(r.resolved_json)};
}

CoreConfigResult override_law(const std::string& name, autopilot::AutopilotConfig& out) {
  if (name.empty()) return {};
  if (const autopilot::LawEntry* e = autopilot::find_law(name); e != nullptr) {
    out.law = e->id;
    return {};
  }
  return {false, "--law: value \"" + name + "\" (accepted: " + law_names() + ")", {}};
}

std::string law_names() {
  std::string s;
  for (const autopilot::LawEntry& e : autopilot::kLaws) s += (s.empty() ? "" : ", ") + std::string(e.name);
  return s;
}

std::vector<std::string> law_name_list() {
  std::vector<std::string> v;
  for (const autopilot::LawEntry& e : autopilot::kLaws) v.emplace_back(e.name);
  return v;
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
