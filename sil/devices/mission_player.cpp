#include "devices/mission_player.hpp"

namespace divepilot::sil::devices {
namespace {

using hal::AutopilotMode;
using hal::ModeRequestCode;

ModeRequestCode request_of(MissionMode m) noexcept {
  switch (m) {
    case MissionMode::depth: return ModeRequestCode::kDepth;
    case MissionMode::altitude: return ModeRequestCode::kAltitude;
    case MissionMode::pitch: return ModeRequestCode::kPitch;
    case MissionMode::surface: return ModeRequestCode::kSurface;
    case MissionMode::abort: return ModeRequestCode::kAbort;
  }
  return ModeRequestCode::kDepth;
}

}  // namespace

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
    if (m.pitch_rad) targets_.pitch_rad = *m.pitch_rad;
    if (m.mode) {
      targets_.mode = request_of(*m.mode);
    } else if (m.pitch_rad) {
      targets_.mode = ModeRequestCode::kPitch;
    } else if (m.altitude_m && !m.depth_m) {
      targets_.mode = ModeRequestCode::kAltitude;
    } else if (m.depth_m) {
      targets_.mode = ModeRequestCode::kDepth;  // a new depth after a pitch leg: back to depth
    }
  }
  return targets_;
}

ModeRequestCode MissionPlayer::request(std::optional<AutopilotMode> reported) noexcept {
  const ModeRequestCode leg = targets_.mode;
  ModeRequestCode r = ModeRequestCode::kNone;
  const AutopilotMode mode = reported.value_or(AutopilotMode::kBoot);
  // SURFACE/ABORT it did not ask for in its previous frame: the autopilot's own decision.
  const bool took_over = (mode == AutopilotMode::kSurface && last_request_ != ModeRequestCode::kSurface) ||
                         (mode == AutopilotMode::kAbort && last_request_ != ModeRequestCode::kAbort);
  if (took_over && leg != ModeRequestCode::kSurface && leg != ModeRequestCode::kAbort) stood_down_ = true;
  if (stood_down_) {
    r = ModeRequestCode::kNone;
  } else if (leg == ModeRequestCode::kSurface || leg == ModeRequestCode::kAbort) {
    r = leg;
  } else {
    switch (mode) {
      case AutopilotMode::kBoot:
      case AutopilotMode::kIdle: r = ModeRequestCode::kArm; break;
      case AutopilotMode::kArmed:
      case AutopilotMode::kDepth:
      case AutopilotMode::kAltitude:
      case AutopilotMode::kPitch:
      case AutopilotMode::kSurface:  // after its own surface leg: on to the next leg
      case AutopilotMode::kAbort: r = leg; break;
    }
  }
  last_request_ = r;
  return r;
}

}  // namespace divepilot::sil::devices
