#pragma once
// The mission computer: the scenario's [[mission.setpoint]] list played against time, and the
// mode requests a real mission computer makes around it. Each entry changes only the fields it
// names (the scenario's rule); the leg's mode is the entry's `mode`, else pitch while it gives a
// pitch set point, altitude when it gives an altitude and no depth, depth when it gives a depth.
//
// Arming (request()): the autopilot starts in BOOT, then IDLE (disarmed) and rejects mission
// modes until ARMED. So while the last AUTOPILOT_STATUS says BOOT or IDLE (or none came yet) the
// mission computer asks for ARM; once the autopilot is ARMED or flying a mission mode, for the
// leg's mode. A leg of mode surface/abort is asked for whatever the state. When the autopilot
// reports SURFACE or ABORT that this mission computer did not ask for (its failsafe acted), it
// stands down: from then on it sends kNone (and keeps sending its set points) for the rest of the
// run, so it never re-arms or re-starts a mission the autopilot aborted. kNone rather than
// repeating the mission mode, because a mode manager would have to reject the repeats frame
// after frame, and rather than the abort itself, which would be the mission computer claiming a
// decision it did not make.
//
// Allocation-free after construction (it only walks the scenario's vector with an index, time
// never goes back).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "divepilot/hal/autopilot_mode.hpp"
#include "physics/scenario.hpp"

namespace divepilot::sil::devices {

struct MissionTargets {
  double depth_m{0.0};
  double altitude_m{0.0};
  double speed_m_s{0.0};
  double pitch_rad{0.0};
  hal::ModeRequestCode mode{hal::ModeRequestCode::kDepth};  // the leg's mode (request() decides what is sent)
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

  // The MISSION_MODE request of the frame about to be sent, from the mode in the last
  // AUTOPILOT_STATUS received (nothing: none received yet). Call once per MISSION_MODE frame.
  hal::ModeRequestCode request(std::optional<hal::AutopilotMode> reported) noexcept;
  // The autopilot took over (SURFACE/ABORT not asked for): only kNone from now on.
  [[nodiscard]] bool stood_down() const noexcept { return stood_down_; }
  [[nodiscard]] hal::ModeRequestCode last_request() const noexcept { return last_request_; }

 private:
  const std::vector<MissionSetpoint>& mission_;
  std::size_t next_{0};
  MissionTargets targets_{};
  hal::ModeRequestCode last_request_{hal::ModeRequestCode::kNone};
  bool stood_down_{false};
};

// Sends a periodic frame every `every` control steps, starting at step 0 (10 Hz at 50 Hz: every 5).
[[nodiscard]] constexpr std::int64_t steps_per_period(double control_rate_hz, double frame_rate_hz) noexcept {
  const double n = control_rate_hz / frame_rate_hz;
  const auto r = static_cast<std::int64_t>(n + 0.5);
  return r < 1 ? 1 : r;
}

}  // namespace divepilot::sil::devices
