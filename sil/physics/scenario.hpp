#pragma once
// A scenario: which vehicle (and how the truth is perturbed), actuators, environment, sensors,
// initial state, duration, seed and the mission the autopilot will fly. Loaded from TOML with
// every key and range checked (scenario_loader.cpp).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "physics/current.hpp"
#include "physics/fault_schedule.hpp"
#include "physics/seabed.hpp"
#include "physics/sensor_suite.hpp"
#include "physics/stern_plane_servo.hpp"
#include "physics/thruster.hpp"
#include "physics/vehicle_file.hpp"
#include "physics/vehicle_state.hpp"
#include "physics/waves.hpp"

namespace divepilot::sil {

// The mode a mission entry asks for. Without `mode` an entry with pitch_rad asks for pitch, one
// with altitude_m and no depth_m for altitude, one with depth_m for depth; otherwise the mode stays.
enum class MissionMode : std::uint8_t { depth, altitude, pitch, surface, abort };

// A set point change at t_s; absent fields keep their previous value.
struct MissionSetpoint {
  double t_s = 0.0;
  std::optional<double> depth_m;
  std::optional<double> altitude_m;
  std::optional<double> pitch_rad;
  std::optional<double> speed_m_s;
  std::optional<double> rpm;
  std::optional<MissionMode> mode;
};

// [expect]: what the fault campaign (tools/fault-campaign) checks after the run. The simulator
// itself ignores it; the loader only validates it, so a misspelt fault name fails at load time.
struct ScenarioExpect {
  bool present = false;                       // the scenario has an [expect] table
  std::vector<std::string> faults;            // FaultId names (firmware/cycle/fault_id.hpp) that must be raised
  std::optional<bool> no_faults;              // true: no fault at all may be raised
  std::optional<std::string> mode;            // DEPTH, PITCH, ALTITUDE (stays), SURFACE, ABORT (reached)
  std::optional<bool> degraded;               // the degraded flag must come up (true) / must not (false)
  std::optional<long long> detect_within_cycles;  // first of `faults` raised within this many cycles
  std::optional<double> max_depth_margin_m;   // limit - max truth depth >= this (may be negative)
  std::optional<double> min_altitude_m;       // truth altitude after the reference time >= this
};

struct Scenario {
  std::string file;
  std::vector<std::string> bases;  // [scenario] base chain, nearest first (physics/scenario_document.hpp)
  std::string name;
  double duration_s = 60.0;
  double control_rate_hz = 50.0;
  int substeps = 4;
  std::uint64_t seed = 1;

  VehicleDescription nominal_vehicle;  // as in the vehicle file (what a designer linearises)
  Perturbation perturbation;
  VehicleDescription vehicle;          // the perturbed truth the simulator flies

  control::SternPlaneServoParams servo;
  control::ThrusterShaftParams thruster;

  StateVector initial_state = StateVector::Zero();
  double initial_plane_rad = 0.0;
  double initial_rpm = 0.0;

  WaveConfig waves;
  CurrentConfig current;
  Seabed seabed;
  SensorSuiteConfig sensors;

  std::vector<MissionSetpoint> mission;
  FaultSchedule faults;  // [[fault]] tables, in file order

  ScenarioExpect expect;  // [expect], for tools/fault-campaign

  std::string autopilot_config;  // [autopilot] config, resolved; empty if the table is absent
  std::string autopilot_law;     // [autopilot] law; empty: the configuration's own
};

// Throws ConfigError with file:line, key, value and the allowed range on any problem. The file may
// build on base files ([scenario] base, physics/scenario_document.hpp); relative paths inside
// (vehicle file, seabed CSV, autopilot config) are taken relative to the folder of the file that
// sets them, and messages name the file and line a value came from.
[[nodiscard]] Scenario load_scenario(const std::string& path);
// Same, with [scenario] seed replaced by `seed_override` (divepilot-sim --seed) before any random
// stream is derived from it.
[[nodiscard]] Scenario load_scenario(const std::string& path, std::optional<std::uint64_t> seed_override);

// Independent, reproducible seeds for each random consumer (splitmix64 of seed and stream id).
[[nodiscard]] std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t stream) noexcept;

}  // namespace divepilot::sil
