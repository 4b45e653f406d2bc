#pragma once
#include <unistd.h>

#include <filesystem>
// The shipped REMUS 100 vehicle file, loaded once per test; tests adjust a copy of its parameters.

#include <string>

#include "physics/remus100_vehicle.hpp"
#include "physics/vehicle_file.hpp"

namespace divepilot::sil::test {

inline std::string sil_path(const std::string& rel) { return std::string(DIVEPILOT_SIL_DIR) + "/" + rel; }

// A scratch folder of this test process: CTest runs every TEST as its own process, in parallel,
// so a fixed name would be shared (and raced on) by tests running at the same time.
inline std::filesystem::path scratch_dir(const std::string& name) {
  return std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
}

inline Remus100Parameters shipped_remus100() {
  return load_vehicle_file(sil_path("vehicles/remus100.toml")).remus100;
}

inline Remus100Parameters neutral_remus100() {
  Remus100Parameters p = shipped_remus100();
  p.buoyancy_N = p.weight_N;
  return p;
}

constexpr double kRpmToRadS = 2.0 * 3.141592653589793 / 60.0;

}  // namespace divepilot::sil::test
