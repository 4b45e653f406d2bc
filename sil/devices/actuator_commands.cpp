#include "devices/actuator_commands.hpp"

namespace divepilot::sil::devices {

using hal::drivers::FrameStatus;

bool ActuatorCommands::handle(const hal::CanFrame& frame) noexcept {
  if (frame.id == PlaneReceiver::kId && plane_deaf_) {
    arrived_ |= kPlane;
    ++counters_.plane_unheard;
    return true;
  }
  if (frame.id == RpmReceiver::kId && rpm_deaf_) {
    arrived_ |= kRpm;
    ++counters_.rpm_unheard;
    return true;
  }
  FrameStatus s = plane_.handle(frame);
  if (s != FrameStatus::kNotMine) {
    arrived_ |= kPlane;
    if (s == FrameStatus::kValid) {
      commands_.plane_rad = plane_.latest().angle_rad;
      ++counters_.plane_applied;
    } else {
      ++counters_.plane_rejected;
    }
    return true;
  }
  s = rpm_.handle(frame);
  if (s != FrameStatus::kNotMine) {
    arrived_ |= kRpm;
    if (s == FrameStatus::kValid) {
      commands_.rpm = rpm_.latest().speed_rpm;
      ++counters_.rpm_applied;
    } else {
      ++counters_.rpm_rejected;
    }
    return true;
  }
  return false;
}

void ActuatorCommands::end_cycle() noexcept {
  if ((arrived_ & kPlane) == 0U) ++counters_.plane_missing;
  if ((arrived_ & kRpm) == 0U) ++counters_.rpm_missing;
}

}  // namespace divepilot::sil::devices
