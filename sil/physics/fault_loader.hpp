#pragma once
// Reading of the scenario's [[fault]] tables (called by load_scenario once [scenario] is known:
// the duration bounds start_s and the seed gives each fault its own random stream).

#include <cstdint>

#include "physics/fault_schedule.hpp"
#include "physics/toml_reader.hpp"

namespace divepilot::sil {

// Throws ConfigError (file:line, key, value, accepted range or values) on an unknown kind, a key
// the kind does not have, a missing key or a value out of range.
[[nodiscard]] FaultSchedule read_faults(TomlReader& root, double duration_s, std::uint64_t seed);

}  // namespace divepilot::sil
