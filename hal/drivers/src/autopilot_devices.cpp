#include "divepilot/hal/drivers/autopilot_devices.hpp"

namespace divepilot::hal::drivers {

FrameStatus AutopilotDevices::handle(const CanFrame& frame) noexcept {
  FrameStatus s = pressure.handle(frame);
  if (s != FrameStatus::kNotMine) {
    mark(Device::kPressure);
    return s;
  }
  if ((s = attitude.handle(frame)) != FrameStatus::kNotMine) {
    mark(Device::kAttitude);
    return s;
  }
  if ((s = stern_servo.handle(frame)) != FrameStatus::kNotMine) {
    mark(Device::kSternServo);
    return s;
  }
  if ((s = thruster.handle(frame)) != FrameStatus::kNotMine) {
    mark(Device::kThruster);
    return s;
  }
  if ((s = echo_down.handle(frame)) != FrameStatus::kNotMine) {
    mark(Device::kEchoDown);
    return s;
  }
  if ((s = echo_ahead.handle(frame)) != FrameStatus::kNotMine) {
    mark(Device::kEchoAhead);
    return s;
  }
  if ((s = speed_log.handle(frame)) != FrameStatus::kNotMine) {
    mark(Device::kSpeedLog);
    return s;
  }
  if ((s = mission.handle(frame)) != FrameStatus::kNotMine) return s;
  if ((s = nodes.handle(frame)) != FrameStatus::kNotMine) return s;
  if (const auto closes = lockstep_marker_counter(frame)) {
    marker_ = closes;
    return FrameStatus::kValid;
  }
  ++unknown_frames_;
  return FrameStatus::kNotMine;
}

}  // namespace divepilot::hal::drivers
