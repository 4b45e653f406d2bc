#pragma once
// The mission computer's script: the scenario's [[mission.setpoint]] list played against time.
// Each entry changes only the fields it names (the scenario's rule); the mode asked for is depth,
// or pitch while the mission gives a pitch set point. Allocation-free after construction (it only
// walks the scenario's vector with an index, time never goes back).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "divepilot/hal/autopilot_mode.hpp"
#include "physics/scenario.hpp"

namespace divepilot::sil::devices {

struct MissionTargets {
  double depth_m{0.0};
  double altitude_m{0.0};
  double speed_m_s{0.0};
  double pitch_rad{0.0};
  hal::ModeRequestCode mode{hal::ModeRequestCode::kDepth};
};

class MissionPlayer {
 public:
  // Before the first entry the mission holds `initial_depth_m` (where the vehicle starts) in depth
  // mode, so a mission that starts late does not drive the vehicle to the surface.
  MissionPlayer(const std::vector<MissionSetpoint>& mission, double initial_depth_m);

  // The targets in force at t_s (entries with t_s' <= t_s applied). t_s must not decrease.
  const MissionTargets& at(double t_s) noexcept;
  [[nodiscard]] const MissionTargets& current() const noexcept { return targets_; }
  // Index of the next entry not yet applied (for tests).
  [[nodiscard]] std::size_t applied() const noexcept { return next_; }

 private:
  const std::vector<MissionSetpoint>& mission_;
  std::size_t next_{0};
  MissionTargets targets_{};
};

// Sends a periodic frame every `every` control steps, starting at step 0 (10 Hz at 50 Hz: every 5).
[[nodiscard]] constexpr std::int64_t steps_per_period(double control_rate_hz, double frame_rate_hz) noexcept {
  const double n = control_rate_hz / frame_rate_hz;
  const auto r = static_cast<std::int64_t>(n + 0.5);
  return r < 1 ? 1 : r;
}

}  // namespace divepilot::sil::devices
