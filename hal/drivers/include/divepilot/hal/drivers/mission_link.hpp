#pragma once

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/frame_channel.hpp"

namespace divepilot::hal::drivers {

template <>
struct FrameMapping<MissionSetpoints> {
  static constexpr std::size_t kDepth = signal_index<can::kMissionSetpoint>("depth_setpoint");
  static constexpr std::size_t kAltitude = signal_index<can::kMissionSetpoint>("altitude_setpoint");
  static constexpr std::size_t kSpeed = signal_index<can::kMissionSetpoint>("speed_setpoint");

  static void to_values(const MissionSetpoints& s, std::span<double> v) noexcept {
    v[kDepth] = s.depth_m;
    v[kAltitude] = s.altitude_m;
    v[kSpeed] = s.speed_m_s;
  }
  static void from_values(std::span<const double> v, MissionSetpoints& s) noexcept {
    s.depth_m = v[kDepth];
    s.altitude_m = v[kAltitude];
    s.speed_m_s = v[kSpeed];
  }
};

template <>
struct FrameMapping<MissionModeRequest> {
  static constexpr std::size_t kMode = signal_index<can::kMissionMode>("mode_request");
  static constexpr std::size_t kPitch = signal_index<can::kMissionMode>("pitch_setpoint");

  static void to_values(const MissionModeRequest& m, std::span<double> v) noexcept {
    v[kMode] = static_cast<double>(m.mode);
    v[kPitch] = m.pitch_rad;
  }
  static void from_values(std::span<const double> v, MissionModeRequest& m) noexcept {
    m.mode = static_cast<ModeRequestCode>(static_cast<std::uint8_t>(v[kMode]));  // range-checked 0..8
    m.pitch_rad = v[kPitch];
  }
};

template <>
struct FrameMapping<AutopilotStatus> {
  static constexpr std::size_t kMode = signal_index<can::kAutopilotStatus>("mode");
  static constexpr std::size_t kFaults = signal_index<can::kAutopilotStatus>("faults");
  static constexpr std::size_t kCycle = signal_index<can::kAutopilotStatus>("cycle_counter");
  static constexpr std::size_t kDepth = signal_index<can::kAutopilotStatus>("depth");
  static constexpr std::size_t kPitch = signal_index<can::kAutopilotStatus>("pitch");
  static constexpr std::size_t kAltitude = signal_index<can::kAutopilotStatus>("altitude");

  static void to_values(const AutopilotStatus& s, std::span<double> v) noexcept {
    v[kMode] = static_cast<double>(s.mode);
    v[kFaults] = static_cast<double>(s.faults & 0x0FFFU);
    v[kCycle] = s.cycle_counter;
    v[kDepth] = s.depth_m;
    v[kPitch] = s.pitch_rad;
    v[kAltitude] = s.altitude_m;
  }
  static void from_values(std::span<const double> v, AutopilotStatus& s) noexcept {
    s.mode = static_cast<AutopilotMode>(static_cast<std::uint8_t>(v[kMode]));
    s.faults = static_cast<std::uint16_t>(v[kFaults]);
    s.cycle_counter = static_cast<std::uint8_t>(v[kCycle]);
    s.depth_m = v[kDepth];
    s.pitch_rad = v[kPitch];
    s.altitude_m = v[kAltitude];
  }
};

// Autopilot side of the mission computer link: set points and mode requests in (alive counter + CRC
// checked), status out. The status frame is also what any bus monitor reads.
class MissionLinkDriver {
 public:
  FrameStatus handle(const CanFrame& frame) noexcept {
    const FrameStatus s = setpoints_.handle(frame);
    return s != FrameStatus::kNotMine ? s : mode_.handle(frame);
  }
  [[nodiscard]] can::CodecResult encode(const AutopilotStatus& status, CanFrame& out) noexcept {
    return status_.encode(status, out);
  }

  // After the link went stale: the next frames start new counter sequences instead of counting skips.
  void resynchronise() noexcept {
    setpoints_.resynchronise();
    mode_.resynchronise();
  }

  [[nodiscard]] const MissionSetpoints& setpoints() const noexcept { return setpoints_.latest(); }
  [[nodiscard]] bool has_setpoints() const noexcept { return setpoints_.has_value(); }
  [[nodiscard]] const MissionModeRequest& mode_request() const noexcept { return mode_.latest(); }
  [[nodiscard]] bool has_mode_request() const noexcept { return mode_.has_value(); }
  [[nodiscard]] const FrameStatistics& setpoint_statistics() const noexcept { return setpoints_.statistics(); }
  [[nodiscard]] const FrameStatistics& mode_statistics() const noexcept { return mode_.statistics(); }

 private:
  FrameReceiver<MissionSetpoints, can::kMissionSetpoint> setpoints_{};
  FrameReceiver<MissionModeRequest, can::kMissionMode> mode_{};
  FrameSender<AutopilotStatus, can::kAutopilotStatus> status_{};
};

// Mission-computer side (simulator, bench tools).
using MissionSetpointSender = FrameSender<MissionSetpoints, can::kMissionSetpoint>;
using MissionModeSender = FrameSender<MissionModeRequest, can::kMissionMode>;
using AutopilotStatusReceiver = FrameReceiver<AutopilotStatus, can::kAutopilotStatus>;

}  // namespace divepilot::hal::drivers
