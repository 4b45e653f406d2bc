#pragma once
// The fully resolved scenario as JSON (divepilot-sim --scenario F --check --json): every value the
// loader resolved, defaults filled in, base files merged, angles in rad as the simulator uses
// them. Keys in a fixed order, numbers in the shortest form that reads back to the same double,
// so two outputs are equal byte for byte exactly when the scenarios are. Only "file" (the path
// given) and "bases" (the chain of base files) depend on how the scenario is written; they are the
// first two lines after the opening brace. A value the JSON cannot hold (a fault lasting to the
// end: end_s = inf) and an absent optional value are null.

#include <string>

#include "physics/scenario.hpp"

namespace divepilot::sil {

[[nodiscard]] std::string scenario_json(const Scenario& s);

}  // namespace divepilot::sil
