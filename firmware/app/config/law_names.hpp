#pragma once
// The names of the law table (autopilot/law_table.hpp) as strings, for the start-up code that
// checks or lists them (the loaders' accepted values, CLI11's --law check). Not flight code: it
// allocates.

#include <string>
#include <vector>

#include "autopilot/law_table.hpp"

namespace divepilot::app::config {

[[nodiscard]] inline std::vector<std::string> law_names() {
  std::vector<std::string> names;
  for (const autopilot::LawEntry& e : autopilot::kLaws) names.emplace_back(e.name);
  return names;
}

}  // namespace divepilot::app::config
