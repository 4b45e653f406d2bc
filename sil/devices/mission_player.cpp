#include "devices/mission_player.hpp"

namespace divepilot::sil::devices {

MissionPlayer::MissionPlayer(const std::vector<MissionSetpoint>& mission, double initial_depth_m) : mission_(mission) {
  targets_.depth_m = initial_depth_m;
}

const MissionTargets& MissionPlayer::at(double t_s) noexcept {
  // Half a microsecond of slack: t = k·dt in floating point may land just below a t_s of 5.0.
  constexpr double kSlack = 5e-7;
  while (next_ < mission_.size() && mission_[next_].t_s <= t_s + kSlack) {
    const MissionSetpoint& m = mission_[next_++];
    if (m.depth_m) targets_.depth_m = *m.depth_m;
    if (m.altitude_m) targets_.altitude_m = *m.altitude_m;
    if (m.speed_m_s) targets_.speed_m_s = *m.speed_m_s;
    if (m.pitch_rad) {
      targets_.pitch_rad = *m.pitch_rad;
      targets_.mode = hal::ModeRequestCode::kPitch;
    } else if (m.depth_m) {
      targets_.mode = hal::ModeRequestCode::kDepth;  // a new depth after a pitch leg: back to depth
    }
  }
  return targets_;
}

}  // namespace divepilot::sil::devices
