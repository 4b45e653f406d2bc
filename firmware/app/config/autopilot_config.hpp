#pragma once
// Autopilot/vehicle configuration read from TOML at start-up (vehicle computer and host tools).
// Not flight code: it runs once before the cycle starts, may allocate and uses std::string for
// its error messages. Every key carries its unit in the name; missing keys keep the defaults
// below (seed 1, sec. VI, in feet), bad ones are reported with the key, the value and the range.

#include <string>

#include "control/observer/luenberger_observer.hpp"
#include "control/observer/state_source.hpp"
#include "control/adaptive_smc/adaptive_sliding_mode.hpp"
#include "control/self_tuning/self_tuning_smc.hpp"
#include "control/smc/sliding_mode_controller.hpp"
#include "core/poles.hpp"
#include "model/dive_plane_model.hpp"

namespace divepilot::app::config {

using control::StateSource;

struct SternPlaneConfig {
  double limit_rad{0.4};
  double rate_limit_rad_per_s{0.35};
  double time_constant_s{0.1};   // T_E of seed 4 eq. 9
  double gain{1.0};              // K_E
  double deadband_rad{0.0};
};

struct ThrusterConfig {
  double time_constant_s{0.5};   // T_M of seed 4 eq. 8
  double gain{1.0};              // K_M
  double rpm_min{0.0};
  double rpm_max{1500.0};
};

struct AutopilotConfig {
  double cycle_period_s{0.02};
  model::DivePlaneModel model{};
  core::Poles<3> smc_poles{0.0, -0.25, -0.27};
  control::SlidingModeGains smc{};
  StateSource state_source{StateSource::measured};
  core::Poles<3> observer_poles{-4.5, -4.75, -4.95};
  control::MeasuredChannels measured{};
  core::Poles<3> adaptive_poles{-0.5, -0.25, -0.27};  // first: lambda of the surface
  control::AdaptiveSmcGains adaptive{};
  control::SelfTuningConfig identification{};  // period_s, u0 and poles follow cycle/model/smc
  SternPlaneConfig stern_plane{};
  ThrusterConfig thruster{};
};

struct LoadResult {
  bool ok{true};
  std::string message;  // "file:key: value ... (accepted: ...)" on failure
};

/// Reads `path` over the defaults in `out`. On failure `out` is left as it was.
[[nodiscard]] LoadResult load_autopilot_config(const std::string& path, AutopilotConfig& out);

/// Same, from TOML text (`source_name` is used in messages).
[[nodiscard]] LoadResult parse_autopilot_config(const std::string& toml_text,
                                                const std::string& source_name,
                                                AutopilotConfig& out);

}  // namespace divepilot::app::config
